rotate(a = 30, v = [0, 0, 0]) cube();
rotate(a = 30, v = [1, 0]) cube();
rotate(a = 30, v = "x") cube();
