scale([1, 2, 3]) cube();
scale(v = [-1, 1, 1]) cube();
