scale() cube();
scale("x") cube();
scale([1, 2, 3, 4]) cube();
scale([1, "a", 2]) cube();
scale([0, 0, 0]) cube();
