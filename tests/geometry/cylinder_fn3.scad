// cylinder fn3
// compare: counts
cylinder(h = 2, r = 1, $fn = 3);
