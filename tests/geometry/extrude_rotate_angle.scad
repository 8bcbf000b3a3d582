// partial angles, negative angle, end caps
rotate_extrude(angle=270, $fn=24) translate([3,0]) circle(1, $fn=10);
translate([0,0,4]) rotate_extrude(angle=-90, $fn=8) translate([10,0]) square(1);
