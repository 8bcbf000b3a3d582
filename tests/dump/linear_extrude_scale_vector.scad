linear_extrude(height = 3, scale = [2, 0.5]) square();
linear_extrude(height = 3, scale = [1, 2, 3]) square();
linear_extrude(height = 3, scale = [3]) square();
linear_extrude(height = 3, scale = "x") square();
