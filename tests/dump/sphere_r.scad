sphere(3);
sphere(r = 2);
sphere(r = 0.25);
