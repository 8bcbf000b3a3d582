// empty cube zero
cube(0);
