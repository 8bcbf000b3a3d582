translate([1, 0, 0]) translate([0, 1, 0]) translate([0, 0, 1]) cube();
translate([1, 1, 1]) { cube(); sphere(); }
