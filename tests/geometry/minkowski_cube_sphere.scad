// minkowski cube sphere
minkowski() { cube([3, 2, 1]); sphere(0.5, $fn = 8); }
