// echo expressions print, then evaluate to their body.
x = echo("computing x") 5;
echo(x);
echo(echo("inner") "outer");
function f(n) = echo(n = n) n <= 0 ? 0 : f(n - 1);
echo(f(2));
echo(echo() 7);
y = echo(a = 1, b = [2, 3], "c") undef;
echo(y);
echo([for (i = [0:2]) echo(i = i) i]);
