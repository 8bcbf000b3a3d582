// Statements with children: echo, assert and let take children; children() at top level.
children();
children(0);
echo($children);
echo("with child") echo("child of echo");
assert(true) echo("child of assert");
let (a = 1) { echo("let block", a); b = a + 1; echo(b); }
for (i = [0:1], $j = [5]) echo(i, $j);
module m(a) echo(a, $fn);
m($fn = 3, a = 1);
m(a = 2, 7);
cube(1, $fn = 3, center = true, extra = 1);
echo(parent_module(0));
echo(parent_module());
