linear_extrude(height = 10, slices = 5) square();
linear_extrude(height = 10, slices = 0) square();
linear_extrude(height = 10, slices = 2.5) square();
