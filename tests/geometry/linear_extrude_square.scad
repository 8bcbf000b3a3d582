// linear extrude square
linear_extrude(height = 2) square([3, 1]);
