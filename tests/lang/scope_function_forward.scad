// Functions and modules can be used before their definition.
echo(later(2));
early();
function later(x) = x * 3;
module early() echo("module defined below");
function uses_global() = gl;
echo(uses_global());
gl = "global defined after the function";
