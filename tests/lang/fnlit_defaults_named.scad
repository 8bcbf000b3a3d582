// Defaults and named arguments with function literals.
f = function(a, b = 10, c = a) [a, b, c];
echo(f(1));
echo(f(1, 2));
echo(f(1, 2, 3));
echo(f(b = 5, a = 2));
echo(f(c = 9));
echo(f(1, 2, 3, 4));
echo(f(d = 1));
