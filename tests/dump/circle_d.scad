circle(d = 3);
circle(d = 10, $fn = 7);
