sphere(r = 1, d = 4);
sphere(5, d = 3);
