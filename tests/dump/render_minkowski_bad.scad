render(convexity = "a") cube();
render(convexity = -1) cube();
minkowski(convexity = undef) cube();
minkowski(convexity = 2.5) cube();
