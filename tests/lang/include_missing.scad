// Including a file that does not exist.
echo("before");
include <lib/does_not_exist.scad>
echo("after");
