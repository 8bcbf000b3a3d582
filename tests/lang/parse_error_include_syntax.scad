// The included file has a syntax error.
echo("main");
include <lib/bad_syntax.scad>
echo("after");
