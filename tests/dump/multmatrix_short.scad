multmatrix([[2, 0], [0, 3]]) cube();
multmatrix([[1, 2, 3]]) cube();
multmatrix([]) cube();
multmatrix([[1, 0, 0, 0, 9], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [5, 5, 5, 5]]) cube();
