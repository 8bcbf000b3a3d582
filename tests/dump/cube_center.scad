cube(2, center = true);
cube(size = [1, 2, 3], center = true);
cube(center = true);
cube([1, 1, 1], false);
cube(3, true);
