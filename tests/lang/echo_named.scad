// Named arguments in echo and their spacing.
echo(a = 1);
echo(a = 1, b = 2);
echo(1, b = 2, 3);
echo(x = [1, 2], y = "s", z = undef);
echo($a = 5);
echo(a = echo("inner") 1);
