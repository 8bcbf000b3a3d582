linear_extrude(height = 1, scale = -2) square();
linear_extrude(height = 1, scale = [-1, 2]) square();
linear_extrude(height = 1, convexity = -2) square();
linear_extrude(height = 1, convexity = 2.7) square();
