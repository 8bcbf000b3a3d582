// A used file's own uses are visible to it but not to the user.
use <lib/uses_sub.scad>
echo(outer_fn());
outer_mod();
echo(reads_private());
echo(inner_fn());
inner_mod();
