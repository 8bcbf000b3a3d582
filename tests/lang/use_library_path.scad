// use through OPENSCADPATH.
use <pathlib.scad>
echo(pathlib_fn());
pathlib_mod();
echo(pathlib_var);
