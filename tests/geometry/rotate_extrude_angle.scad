// rotate extrude angle
rotate_extrude(angle = 120, $fn = 24) translate([2, 0]) square([1, 2]);
