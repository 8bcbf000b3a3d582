// A function or module defined twice: the last definition wins.
function f() = "first";
function f() = "second";
echo(f());
module m() echo("first m");
module m() echo("second m");
m();
