// A failing assert in a used module.
use <lib/asserts.scad>
lib_check_mod(5);
echo("passed");
lib_check_mod(-5);
