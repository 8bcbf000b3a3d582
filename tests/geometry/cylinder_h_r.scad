// cylinder h r
// compare: counts
cylinder(h = 5, r = 2);
