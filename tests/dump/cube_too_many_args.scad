cube(1, true, 3);
cube(foo = 1);
cube(size = 2, $fn = 5);
