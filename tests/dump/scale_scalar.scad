scale(2) cube();
scale(v = 0.5) sphere();
