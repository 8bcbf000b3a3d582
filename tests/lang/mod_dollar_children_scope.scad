// $children inside functions called from a module, and in nested modules.
function kids() = $children;
module m() { echo("m", $children, kids()); n(); }
module n() echo("n", $children);
m() { echo(1); echo(2); }
echo("top", $children, kids());
