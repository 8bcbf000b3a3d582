// Local definitions win over used ones.
use <lib/defs.scad>
function lib_fn(x) = "local lib_fn";
module lib_mod() echo("local lib_mod");
echo(lib_fn(1));
lib_mod();
