// nested booleans
difference() { union() { cube(3, center = true); sphere(2, $fn = 16); } intersection() { cylinder(h = 5, r = 1, center = true, $fn = 12); cube([1.5, 1.5, 6], center = true); } }
