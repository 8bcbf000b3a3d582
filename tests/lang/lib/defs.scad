// Helper (not a corpus entry): variables, a function, a module and an echo.
lib_var = "lib_var from defs";
shared = "shared from defs";
function lib_fn(x) = str("lib_fn(", x, ")");
module lib_mod(a = 1) echo("lib_mod", a, lib_var);
echo("defs.scad top level");
