sphere("a");
sphere(undef);
sphere([1, 2]);
sphere(true);
sphere(d = "x");
