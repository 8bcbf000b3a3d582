// coplanar touching faces
cube([1, 2, 3]); translate([0, 0, 3]) cube(1);
