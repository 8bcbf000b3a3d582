// bbox-disjoint children are merged without a Nef union
cube(1); translate([3, 0, 0]) cube(1); translate([0, 3, 0]) sphere(1, $fn = 8);
