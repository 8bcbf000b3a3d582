// translate
// compare: counts
translate([1, -2, 3]) sphere(2, $fn = 12);
