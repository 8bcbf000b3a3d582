// Helper: a used library that includes another file and holds a function literal.
include <use_includes_inc.scad>
module wrap() { echo("wrap", $children); children(); }
function from_inc() = inc_fn(2);
fl = function(x) x * 100;
function call_fl(x) = fl(x);
