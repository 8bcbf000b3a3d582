rotate_extrude(angle = "a") translate([2, 0]) square();
rotate_extrude(angle = 0) translate([2, 0]) square();
rotate_extrude(foo = 1) translate([2, 0]) square();
