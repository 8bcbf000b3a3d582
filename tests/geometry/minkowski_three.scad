// minkowski three
minkowski() { cube(1); sphere(0.25, $fn = 6); cylinder(h = 0.2, r = 0.2, $fn = 6); }
