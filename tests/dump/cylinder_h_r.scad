cylinder(h = 2, r = 1);
cylinder(2, 1);
cylinder(r = 3);
cylinder(h = 4);
