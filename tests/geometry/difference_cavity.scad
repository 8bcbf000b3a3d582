// a fully enclosed cavity: two shells
difference() { cube(4, center = true); cube(2, center = true); }
