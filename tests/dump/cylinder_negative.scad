cylinder(h = -1, r = 1);
cylinder(h = 1, r = -2);
cylinder(h = 1, r1 = 0, r2 = 0);
cylinder(h = 0, d = -4);
