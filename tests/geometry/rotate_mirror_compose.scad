// rotate by non-special angles composed with mirror
mirror([0, 0, 1]) rotate([12.5, -33, 71]) cylinder(h = 3, r1 = 1, r2 = 0.5, $fn = 11);
// compare: counts
