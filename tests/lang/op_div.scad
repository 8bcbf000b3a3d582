// Division, including by zero.
echo(1 / 2, 10 / 4, -7 / 2);
echo(1 / 0, -1 / 0, 0 / 0);
echo(1 / -0, 0 / -1);
echo(1 / 3, 2 / 3);
echo([6, 9] / 3);
echo(6 / [2, 3]);
echo([1, 2] / [1, 2]);
echo("a" / 2);
echo(2 / "a");
echo(undef / 2);
echo(true / 2);
echo(1e-320 / 1e10);
