// resize auto
// compare: counts
resize([4, 0, 0], auto = true) cube([1, 2, 3]);
