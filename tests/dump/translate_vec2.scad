translate([1, 2]) square();
