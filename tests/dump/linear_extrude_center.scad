linear_extrude(height = 2, center = true) square();
linear_extrude(2, true) square();
linear_extrude(2, center = "yes") square();
