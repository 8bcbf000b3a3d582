// hull spheres
hull() { sphere(1, $fn = 12); translate([4, 0, 0]) sphere(0.5, $fn = 12); translate([0, 3, 2]) sphere(0.7, $fn = 8); }
