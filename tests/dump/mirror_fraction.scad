mirror([0.5, 0.5, 0]) cube();
mirror([3, 4]) square();
mirror([1e-200, 0, 0]) cube();
