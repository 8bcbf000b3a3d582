// use imports functions and modules but not variables, and runs no statements.
use <lib/defs.scad>
echo(lib_fn(1));
lib_mod();
echo(lib_var);
