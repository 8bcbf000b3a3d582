import("data/tetra.stl");
import(file = "data/tetra.stl", convexity = 3);
