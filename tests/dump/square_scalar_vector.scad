square(3);
square([2, 5]);
square(size = [0.5, 0.25]);
square(size = 7);
