// A missing file included by an included file.
include <lib/includes_missing.scad>
echo("main");
