minkowski() { cube(); sphere(0.2); }
minkowski(convexity = 5) { square(); circle(0.1); }
minkowski(3) cube();
