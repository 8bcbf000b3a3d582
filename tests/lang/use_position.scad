// use can appear anywhere in the file: it applies to the whole file.
echo(lib_fn("early"));
use <lib/defs.scad>
