// include pastes the file: its variables, functions, modules and statements.
echo("before include");
include <lib/defs.scad>
echo(lib_var);
echo(lib_fn(3));
lib_mod(2);
echo("after include");
