cube([1, 2, 3]);
cube(size = [0.5, 1e-3, 1e6]);
