// Printing function literals: expressions are re-printed from the AST.
echo(function(x) x + 1 - 2 * 3 / 4 % 5);
echo(function(x) (x + 1) * 2);
echo(function(x) x == 1 || x != 2 && x < 3 || x > 4 && x <= 5 || x >= 6);
echo(function(x) [x, [x], [0:1], [0:2:4], []]);
echo(function(x) [for (i = x) i, each x, if (x) 1 else 2]);
echo(function(x) [for (i = 0; i < 3; i = i + 1) i]);
echo(function(x) let (a = 1, b = 2) a);
echo(function(x) assert(x, "m") echo("e") x);
echo(function(x) f(x, a = 1)[0].y);
echo(function(x) "str\"q" + 1.5e-7 + 1e21 + true + undef);
echo(function(x) -x + !x + +x);
echo(function() function(y) y);
echo(function(x) x ? 1 : 2);
echo(function(x) 2 ^ 3 ^ x);
echo(function(x) $fn);
