import("data/triangle.dxf", "0", 4, [3, 4], 0.5);
