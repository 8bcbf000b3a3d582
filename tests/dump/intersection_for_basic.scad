intersection_for (i = [0 : 2]) rotate([0, 0, i * 30]) cube(2, center = true);
