// a 2D child of a 3D difference is dropped with warnings; the 3D result stays
difference() { cube(2); square(1); }
