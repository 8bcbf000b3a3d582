// Helper: includes a file that does not exist, relative to this file.
include <sub/missing_in_sub.scad>
echo("includes_missing");
