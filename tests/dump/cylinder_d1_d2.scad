cylinder(h = 2, d1 = 4, d2 = 2);
cylinder(h = 2, d1 = 1);
cylinder(h = 2, d2 = 1);
cylinder(h = 2, r1 = 1, d2 = 6);
