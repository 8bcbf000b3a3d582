translate([1, 2, 3]);
translate([1, 2, 3]) {}
