// empty difference
difference() { cube(1); cube(1); }
