// Calling a function value held in a $ variable: openscad 2021.01 warns and gives undef
// (whether the value was assigned here, hoisted, or inherited by a module), while a $ name
// holding anything else falls through to the function definitions.
echo($g(2));
$f = function(x) x * 2;
echo($f(3));
g = function(x) x + 1;
echo(g(3));
module m() { echo(inner = $f(5)); }
m();
echo(is_function($f));
echo($h(1));
$k = 5;
echo($k(1));
function $q(x) = x + 1;
echo($q(1));
$g = function(x) x;
