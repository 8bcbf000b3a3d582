rotate_extrude("data/triangle.dxf", "0", [1, 1], 2, 90, 5);
rotate_extrude(file = "", convexity = -3);
rotate_extrude(convexity = 0) square();
rotate_extrude(convexity = 3.9) square();
rotate_extrude(angle = -720) square();
rotate_extrude(angle = 360.5) square();
rotate_extrude(angle = -360) square();
rotate_extrude(angle = -359) square();
