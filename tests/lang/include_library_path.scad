// include and use search the including file's folder first, then OPENSCADPATH.
include <pathlib.scad>
echo(pathlib_var, pathlib_fn());
pathlib_mod();
include <lib/defs.scad>
echo(lib_var);
