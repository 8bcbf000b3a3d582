// sphere fa1
// compare: counts
sphere(r = 100, $fa = 1, $fs = 5);
