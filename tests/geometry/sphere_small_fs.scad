// $fs below 0.01 is clamped to 0.01
// compare: counts
sphere(0.5, $fs = 0.001, $fa = 6);
