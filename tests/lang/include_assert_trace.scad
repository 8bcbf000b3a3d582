// A failing assert in an included function shows the trace across files.
include <lib/asserts.scad>
function local(x) = lib_check(x);
echo(local(1));
echo(local(-1));
