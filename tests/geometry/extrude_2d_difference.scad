// extrude 2d difference
linear_extrude(1) difference() { square(4, center = true); circle(1, $fn = 16); }
