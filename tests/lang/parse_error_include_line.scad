// A parse error in a file included after a few lines: which file and line are named.
echo(1);

include <lib/bad_syntax.scad>
