difference() { cube(2); sphere(1); cylinder(); }
difference() cube();
difference();
