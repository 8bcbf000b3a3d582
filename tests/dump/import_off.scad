import("data/tetra.off");
