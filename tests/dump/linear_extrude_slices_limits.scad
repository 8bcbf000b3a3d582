linear_extrude(height = 1, slices = -3) square();
linear_extrude(height = 1, slices = 0.5) square();
linear_extrude(height = 1, slices = 1) square();
linear_extrude(height = 1, slices = 2147483647) square();
linear_extrude(height = 1, slices = 1e10) square();
linear_extrude(height = 1, slices = "a") square();
linear_extrude(height = 1, twist = "a") square();
linear_extrude(height = 1, twist = 10, slices = 0) square();
