union(1, a = 2) cube();
difference(convexity = 2) { cube(); sphere(); }
intersection(5) cube();
