// linear extrude twist
linear_extrude(height = 5, twist = 90, slices = 10) square(2, center = true);
