// Postfix index, call and member access bind tighter than unary operators.
v = [[1, 2, 3], [4, 5, 6]];
echo(v[1][2], v[0][1], -v[1][0]);
echo([10, 20, 30][1]);
echo("abc"[1]);
p = [7, 8, 9];
echo(p.x, p.y, p.z, -p.x);
f = function(x) [x, x * 2];
echo(f(3)[1]);
g = function() function(y) y + 1;
echo(g()(5));
echo(!v[0][0]);
echo([[1, 2], [3, 4]][1].y);
echo(len(v)[0]);
