// Scoping cases for the evaluator unit test (expected output made by openscad 2021.01).
// Lexical scope, hoisting, reassignment, $ dynamic scope.
a = 1;
echo("hoisted", a, b);
b = a + 1;
a = 10;
module show() echo("show", a, $x);
module setx() { $x = 5; show(); children(); }
setx() show();
show($x = 7);
function getx() = $x;
module callsf() { $x = 3; echo("fn sees", getx()); }
callsf();
echo("top", getx());
module outer() { inner = 4; module nested() echo("nested", inner); nested(); }
outer();
function adder(n) = function(x) x + n;
add2 = adder(2);
echo("closure", add2(5));
echo(let(p = 1, q = p + 1) [p, q]);
for (i = [0:2], j = [i:2]) echo("nested for", i, j);
if (a > 5) echo("then"); else echo("else");
echo([for (i = [0:4]) if (i % 2 == 0) i else -i]);
echo([for (i = 0; i < 4; i = i + 1) i * i]);
echo([each [1, 2], each "ab"]);
module kids() { echo("count", $children); children(0); children([1:$children - 1]); }
kids() { echo("k0"); echo("k1"); echo("k2"); }
module depth() { echo($parent_modules, parent_module(0), parent_module(1)); }
module wrap() depth();
wrap();
function deflt(x, y = a) = [x, y];
echo(deflt(1), deflt(1, 2), deflt(y = 3, x = 4));
echo(deflt(1, 2, 3));
echo(deflt(z = 1));
echo(unknown_var, unknown_fn(1));
unknown_module();
echo(true && undefined_thing, false || 0);
echo(version_num() > 20000000 ? "v" : "old");
