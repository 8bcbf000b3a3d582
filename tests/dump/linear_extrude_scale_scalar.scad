linear_extrude(height = 3, scale = 2) square();
linear_extrude(height = 3, scale = 0) square();
