rotate(a = [10, 0, 0], v = [0, 1, 0]) cube();
