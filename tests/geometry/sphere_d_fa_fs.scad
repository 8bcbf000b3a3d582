// sphere d fa fs
// compare: counts
sphere(d = 4, $fa = 5, $fs = 0.1);
