linear_extrude(undef, undef, 3, undef, 2, true, 10, 4) square();
linear_extrude("data/triangle.dxf", "0", 3, [1, 2], 2, true, 10, 4, 7);
