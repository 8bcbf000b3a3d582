// The used file has a syntax error.
use <lib/bad_syntax.scad>
echo("main");
