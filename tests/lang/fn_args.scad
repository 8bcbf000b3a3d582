// Defaults, named and positional function arguments.
function f(a, b = 2, c = 3) = [a, b, c];
echo(f(1), f(1, 5), f(1, 5, 6));
echo(f(c = 0), f(b = 9, a = 8));
echo(f(1, c = 7));
echo(f(a = 1, 2));
echo(f(undef, undef, undef));
