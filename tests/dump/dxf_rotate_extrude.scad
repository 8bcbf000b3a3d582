dxf_rotate_extrude(file = "data/triangle.dxf");
dxf_rotate_extrude() translate([2, 0]) square();
