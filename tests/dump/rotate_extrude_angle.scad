rotate_extrude(angle = 90) translate([2, 0]) square();
rotate_extrude(270) translate([2, 0]) square();
rotate_extrude(angle = -45) translate([2, 0]) square();
rotate_extrude(angle = 720) translate([2, 0]) square();
