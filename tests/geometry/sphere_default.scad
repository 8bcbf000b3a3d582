// r = 1 with $fs = 2: the 5-fragment minimum
// compare: counts
sphere();
