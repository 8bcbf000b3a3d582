sphere(1, 2);
sphere(1, d = 2, r = 3);
circle(1, 2, 3);
square([1, 2], true, 3);
