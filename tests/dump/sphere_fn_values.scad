sphere(r = 1, $fn = 2.5);
sphere(r = 1, $fn = -3);
sphere(r = 1, $fn = "a");
sphere(r = 1, $fa = "a", $fs = [1]);
