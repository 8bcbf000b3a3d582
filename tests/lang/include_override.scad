// Variables assigned both in the main file and an included file.
shared = "shared from main (before)";
include <lib/defs.scad>
echo(shared);
lib_var = "lib_var overridden in main";
lib_mod();
