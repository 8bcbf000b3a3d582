// Assignments in the child block of a module call are hoisted within that block.
module m() children();
m() { echo("x is", x); x = 1; }
translate([0, 0, 0]) { echo("y is", y); y = 2; y = 3; }
m() { z = 5; m() echo("nested z", z); }
