// Helper: uses a file in a subfolder, relative to this file.
use <sub/inner.scad>
function outer_fn() = str("outer_fn calls ", inner_fn());
module outer_mod() inner_mod();
outer_private = "outer private";
function reads_private() = outer_private;
