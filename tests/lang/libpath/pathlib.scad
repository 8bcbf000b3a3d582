// Helper found only through OPENSCADPATH (the runners set it to tests/lang/libpath).
pathlib_var = "pathlib_var";
function pathlib_fn() = "pathlib_fn";
module pathlib_mod() echo("pathlib_mod", pathlib_unknown);
echo("pathlib.scad top level");
