multmatrix() cube();
multmatrix(5) cube();
multmatrix("x") cube();
multmatrix([[1, "a", 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]) cube();
multmatrix([1, 2, 3]) cube();
