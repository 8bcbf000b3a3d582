// Function literals: map, filter and fold through closures over 20,000 elements.
map = function(f, v) [for (x = v) f(x)];
filter = function(p, v) [for (x = v) if (p(x)) x];
function fold(f, acc, v, i = 0) = i >= len(v) ? acc : fold(f, f(acc, v[i]), v, i + 1);
adder = function(k) function(x) x + k;
v = [for (i = [0:19999]) i];
w = map(adder(3), map(function(x) x * 2, v));
e = filter(function(x) x % 3 == 0, w);
echo(len(w), len(e), fold(function(a, b) a + b, 0, e));
