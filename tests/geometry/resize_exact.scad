// resize exact
// compare: counts
resize([2, 3, 4]) sphere(1, $fn = 12);
