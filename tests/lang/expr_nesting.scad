// let, assert and echo chained.
echo(let (a = 2) assert(a == 2) echo("a is", a) a * 3);
function g(v) = let (n = len(v)) assert(n > 0, "empty") echo(n = n) v[n - 1];
echo(g([4, 5, 6]));
echo(let (f = function(x) x + 1) f(f(1)));
echo([for (i = [0:1]) let (j = i + 1) assert(j > 0) echo(j = j) j]);
