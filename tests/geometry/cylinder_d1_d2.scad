// cylinder d1 d2
// compare: counts
cylinder(h = 3, d1 = 6, d2 = 2, $fn = 20);
