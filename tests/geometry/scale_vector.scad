// scale vector
// compare: counts
scale([2, 0.5, 3]) sphere(1, $fn = 16);
