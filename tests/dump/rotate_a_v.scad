rotate(a = 90, v = [1, 0, 0]) cube();
rotate(45, [1, 1, 0]) cube();
rotate(a = 60, v = [0, 0, 2]) cube();
rotate(30, [1, 2, 3]) cube();
