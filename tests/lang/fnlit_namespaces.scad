// A variable holding a function and a named function with the same name.
function f(x) = "named";
f = function(x) "literal";
echo(f(1));
g = function(x) "only literal";
echo(g(1));
function h(x) = "only named";
echo(h(1));
echo(h);
