// sphere fn30
// compare: counts
sphere(2, $fn = 30);
