translate([1, 2, 3]) rotate([0, 0, 90]) scale(2) mirror([1, 0, 0]) color("blue") cube();
