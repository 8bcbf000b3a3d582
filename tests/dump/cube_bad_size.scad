cube("x");
cube([1, 2]);
cube([1, "a", 3]);
cube([1, 2, 3, 4]);
cube(undef);
cube(true);
