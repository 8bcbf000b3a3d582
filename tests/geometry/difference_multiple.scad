// difference multiple
difference() { cylinder(h = 4, r = 3, $fn = 24); for (i = [0:3]) rotate(i * 90) translate([2, 0, -1]) cylinder(h = 6, r = 0.5, $fn = 8); }
