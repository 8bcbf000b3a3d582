import("data/tetra.stl", center = true, dpi = 96, id = "a", width = 2, height = 3);
import(filename = "data/tetra.stl");
import("data/tetra.stl", foo = 1);
import("data/tetra.stl", "", 2, [0, 0], 1, 6);
