rotate_extrude(file = "data/triangle.dxf");
rotate_extrude(file = "data/triangle.dxf", layer = "0", origin = [1, 1], scale = 3, angle = 90);
