projection(convexity = 3) cube();
projection(false, convexity = 2) cube();
