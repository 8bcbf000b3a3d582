// $fn below 3 gives 3 fragments
// compare: counts
sphere(1, $fn = 2);
