// mirror
// compare: counts
mirror([1, 1, 0]) translate([1, 0, 0]) cube([1, 2, 3]);
