// negative scale flips orientation
// compare: counts
scale([-1, 1, 1]) cylinder(h = 2, r1 = 1, r2 = 2, $fn = 8);
