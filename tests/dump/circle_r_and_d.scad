circle(r = 1, d = 4);
circle(2, d = 1);
