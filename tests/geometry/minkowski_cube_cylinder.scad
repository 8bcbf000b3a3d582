// minkowski cube cylinder
minkowski() { cube(2, center = true); cylinder(h = 1, r = 0.5, $fn = 12); }
