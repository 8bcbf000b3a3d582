// resize partial auto
// compare: counts
resize([2, 4, 0], auto = [true, true, false]) cube([1, 1, 5]);
