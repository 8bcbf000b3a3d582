// cube vector
// compare: counts
cube([1, 2, 3]);
