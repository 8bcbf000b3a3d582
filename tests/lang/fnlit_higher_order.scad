// Map, filter and fold written with function values.
function map(f, v) = [for (x = v) f(x)];
function filter(p, v) = [for (x = v) if (p(x)) x];
function fold(f, acc, v, i = 0) = i >= len(v) ? acc : fold(f, f(acc, v[i]), v, i + 1);
echo(map(function(x) x * x, [1, 2, 3]));
echo(filter(function(x) x % 2 == 1, [1, 2, 3, 4, 5]));
echo(fold(function(a, b) a + b, 0, [1, 2, 3, 4]));
echo(fold(function(a, b) str(a, b), "", ["x", "y", "z"]));
compose = function(f, g) function(x) f(g(x));
inc = function(x) x + 1;
dbl = function(x) x * 2;
echo(compose(inc, dbl)(5), compose(dbl, inc)(5));
echo(map(function(f) f(3), [inc, dbl]));
