// cone tip at the top (r2 = 0)
// compare: counts
cylinder(h = 4, r1 = 2, r2 = 0);
