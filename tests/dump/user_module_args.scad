module box(s = 1, c = false) cube(s, center = c);
box();
box(2, true);
box(c = true, s = [1, 2, 3]);
box(3, extra = 4);
