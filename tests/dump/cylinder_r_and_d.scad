cylinder(h = 1, r = 1, d = 5);
