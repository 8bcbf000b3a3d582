linear_extrude(height = 10, twist = 180, slices = 20) square();
linear_extrude(height = 10, twist = 180, slices = 20, $fn = 8) square();
