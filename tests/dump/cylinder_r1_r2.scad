cylinder(3, 1, 2);
cylinder(h = 3, r1 = 1, r2 = 0);
cylinder(h = 1, r1 = 2);
cylinder(h = 1, r2 = 2);
