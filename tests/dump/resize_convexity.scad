resize([1, 1, 1], convexity = 3) cube();
resize([1, 1, 1], false, 2) cube();
