// let expressions.
echo(let (a = 1) a);
echo(let (a = 1, b = a + 1, c = b * 2) [a, b, c]);
echo(let (a = 1) let (b = 2) a + b);
x = 10;
echo(let (x = x * 2) x, x);
echo(let () 5);
echo(let (a = 1, a = 2) a);
echo(let (u) u);
echo(let ($v = 3) $v);
function f(n) = let (m = n + 1) m * m;
echo(f(2));
echo(let (a = [1, 2]) a[1]);
