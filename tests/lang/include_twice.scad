// The same file included twice.
include <lib/defs.scad>
include <lib/defs.scad>
echo(lib_var);
