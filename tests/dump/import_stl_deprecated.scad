import_stl("data/tetra.stl");
import_stl("data/tetra.stl", convexity = 2);
