mirror([1, 0, 0]) cube();
mirror(v = [0, 1, 0]) cube();
mirror([0, 0, 1]) cube();
mirror([1, 1, 0]) cube();
mirror([1, 2, 3]) cube();
