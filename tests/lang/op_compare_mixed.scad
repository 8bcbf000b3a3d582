// Comparisons across types.
echo(1 == "1", "1" == 1, 1 == [1], [1] == 1);
echo(undef == undef, undef == 0, undef == false, undef == "", undef == []);
echo(true == 1, false == 0, true == 2, true == "true");
echo(1 < "2");
echo("a" < 1);
echo(true < 2, false < true);
echo(undef < 1, 1 < undef);
echo([1] < 2);
echo(undef <= undef, undef >= undef);
echo([0:2] == [0:2], [0:2] == [0, 1, 2], [0:2] != [0:1:2]);
echo([0:2] < [0:3]);
