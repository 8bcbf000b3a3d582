linear_extrude(height = "a") square();
linear_extrude(height = -1) square();
linear_extrude(height = 0) square();
linear_extrude(1, 2, 3) square();
linear_extrude(height = 1, foo = 2) square();
