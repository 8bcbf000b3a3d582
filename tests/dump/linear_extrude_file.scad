linear_extrude(file = "data/triangle.dxf", height = 3);
linear_extrude(file = "data/triangle.dxf", layer = "0", origin = [1, 2], scale = 2, height = 1);
