// cylinder thin
// compare: counts
cylinder(h = 10, r = 0.5, $fs = 0.01);
