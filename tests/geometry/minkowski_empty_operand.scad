// minkowski ignores an empty operand
minkowski() { cube(1); cube(0); }
