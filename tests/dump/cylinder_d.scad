cylinder(h = 1, d = 4);
cylinder(d = 3);
