dxf_linear_extrude(file = "data/triangle.dxf", height = 2, layer = "0", origin = [1, 2], scale = 2);
dxf_linear_extrude(height = 3) square();
