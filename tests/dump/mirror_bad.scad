mirror(1) cube();
mirror("a") cube();
mirror([1, "a", 0]) cube();
mirror([1, 0, 0, 0]) cube();
