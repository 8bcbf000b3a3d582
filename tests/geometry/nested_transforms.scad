// nested transforms
// compare: counts
translate([5, 0, 0]) rotate([0, 0, 45]) scale(2) translate([0, 0, 1]) cube(1, center = true);
