linear_extrude(height = 10, twist = 90) square();
linear_extrude(height = 10, twist = -45.5) square();
linear_extrude(height = 10, twist = 0) square();
