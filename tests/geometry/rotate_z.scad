// rotate z
// compare: counts
rotate(30) cube([2, 1, 1]);
