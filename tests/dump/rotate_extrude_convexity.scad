rotate_extrude(convexity = 7) translate([2, 0]) square();
