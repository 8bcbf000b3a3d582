// The echo statement with positional and named arguments.
echo();
echo(1);
echo(1, 2, 3);
echo(a = 1);
echo(a = 1, "b", c = [2]);
echo("x", undef, true);
echo(str = "named str");
echo($fn = 3);
