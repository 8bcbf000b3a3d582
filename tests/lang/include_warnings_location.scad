// Warnings from an included file name that file.
include <lib/warns.scad>
echo(warn_a);
echo(warn_fn());
warn_mod();
