// color carried
color("red") cube(2); color([0, 1, 0, 0.5]) translate([3, 0, 0]) sphere(1);
