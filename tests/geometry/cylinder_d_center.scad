// cylinder d center
// compare: counts
cylinder(h = 6, d = 4, center = true);
