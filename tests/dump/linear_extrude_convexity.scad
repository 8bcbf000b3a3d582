linear_extrude(height = 1, convexity = 10) square();
