import("data/triangle.dxf");
import("data/triangle.dxf", layer = "0", origin = [1, 2], scale = 2);
import(file = "data/triangle.dxf", $fn = 5);
