// cube center
// compare: counts
cube([2, 3, 4], center = true);
