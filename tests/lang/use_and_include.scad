// use and include of the same file.
use <lib/defs.scad>
include <lib/defs.scad>
echo(lib_var, lib_fn(2));
