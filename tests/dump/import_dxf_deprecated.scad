import_dxf("data/triangle.dxf");
