import("./data/tetra.stl");
import("data/../data/tetra.off");
import("data//triangle.dxf");
