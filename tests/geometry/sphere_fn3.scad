// $fn = 3: the smallest sphere, 2 rings
// compare: counts
sphere(1, $fn = 3);
