cube(5);
cube(size = 2.5);
cube(0.1);
