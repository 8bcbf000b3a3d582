square(2, center = true);
square([1, 2], true);
square(center = true);
square(2, center = 0);
