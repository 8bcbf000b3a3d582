// Addition and subtraction of mismatched types: undef, with a warning in 2021.01.
echo(1 + "a");
echo("a" + "b");
echo("a" + 1);
echo(1 + [1, 2]);
echo([1, 2] + 1);
echo(1 + true);
echo(true + true);
echo(1 + undef);
echo(undef + undef);
echo(1 - "a");
echo([1] - 1);
echo(1 + [0:2]);
echo([0:2] + [0:2]);
f = function(x) x;
echo(f + 1);
