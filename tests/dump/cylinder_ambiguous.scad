cylinder(h = 1, r = 1, r1 = 2);
cylinder(h = 1, r = 1, r2 = 2);
cylinder(h = 1, d = 1, d1 = 2);
cylinder(h = 1, d = 1, d2 = 2);
