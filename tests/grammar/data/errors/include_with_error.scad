echo(0);
include <inc/bad_inner.scad>
echo(1);
