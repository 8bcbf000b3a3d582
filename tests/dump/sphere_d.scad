sphere(d = 4);
sphere(d = 1);
