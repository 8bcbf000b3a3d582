// Variables, functions and modules have separate namespaces.
x = "variable";
function x() = "function";
module x() echo("module");
echo(x, x());
x();
