// sphere fs
// compare: counts
sphere(5, $fs = 0.5);
