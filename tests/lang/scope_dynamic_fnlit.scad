// $ variables seen by function literals depend on the caller, not the definition site.
$v = "top";
f = function() $v;
module m() { $v = "in m"; echo(f()); }
echo(f());
m();
g = let ($v = "let at definition") function() $v;
echo(g());
h = function($v) $v;
echo(h("param"), $v);
