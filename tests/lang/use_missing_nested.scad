// A missing file included by a used file.
use <lib/includes_missing.scad>
echo("main");
