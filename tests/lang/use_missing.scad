// use of a file that does not exist.
use <lib/nope.scad>
echo("after missing use");
