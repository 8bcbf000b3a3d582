// cylinder fn64
// compare: counts
cylinder(h = 1, r = 10, $fn = 64);
