translate([1, 0, 0]) { cube(); !sphere(); }
cylinder();
