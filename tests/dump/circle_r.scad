circle(2);
circle(r = 0.5);
