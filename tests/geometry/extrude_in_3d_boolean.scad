// extrude in 3d boolean
difference() { linear_extrude(2) circle(3, $fn = 20); translate([0, 0, 1]) cube(2, center = true); }
