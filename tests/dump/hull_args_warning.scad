hull(3) cube();
hull(convexity = 2) cube();
