cylinder(h = 2, r = 1, center = true);
cylinder(2, 1, 1, true);
cylinder(2, 1, 1, "true");
