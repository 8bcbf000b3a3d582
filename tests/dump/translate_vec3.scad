translate([1, 2, 3]) cube();
translate(v = [-1, 0.5, 1e-3]) sphere();
