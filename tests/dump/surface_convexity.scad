surface("data/heights.dat", convexity = 4);
