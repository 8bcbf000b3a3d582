sphere(1, $fn = 12);
sphere(1, $fa = 5, $fs = 0.5);
sphere(2, $fn = 0, $fa = 30, $fs = 1);
