// cylinder frustum center
// compare: counts
cylinder(h = 5, r1 = 3, r2 = 1.5, center = true, $fn = 9);
