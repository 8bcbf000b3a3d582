// cylinder fa fs
// compare: counts
cylinder(h = 2, r = 5, $fa = 3, $fs = 0.2);
