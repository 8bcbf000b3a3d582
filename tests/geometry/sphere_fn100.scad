// sphere fn100
// compare: counts
sphere(1, $fn = 100);
