import_off("data/tetra.off");
