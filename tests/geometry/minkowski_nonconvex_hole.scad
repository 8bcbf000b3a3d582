// minkowski nonconvex hole
minkowski() { difference() { cube([4, 4, 1]); translate([1.5, 1.5, -1]) cube([1, 1, 3]); } cube(0.2, center = true); }
