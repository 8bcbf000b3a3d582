// projection of a 3D union (the exact solid's boundary projected)
linear_extrude(1) projection() union() { cube(5); translate([3,3,3]) sphere(3, $fn=12); }
