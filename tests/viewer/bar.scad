// A bar for the viewer tests: 60 x 10 x 10, centered on the origin.
length = 60;
cube([length, 10, 10], center = true);
