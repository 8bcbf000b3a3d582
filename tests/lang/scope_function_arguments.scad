// Parameters, defaults that refer to globals and to earlier parameters.
k = 5;
function f(a, b = k) = [a, b];
function g(a, b = a * 2, c = b + 1) = [a, b, c];
echo(f(1), f(1, 2));
echo(g(1), g(1, 5), g(c = 0, a = 3));
function h(a = b, b = 1) = [a, b];
echo(h());
k = 6;
