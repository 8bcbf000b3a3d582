// linear extrude scale
linear_extrude(height = 3, scale = [0.5, 2]) circle(1, $fn = 12);
