surface("data/heights.dat");
surface(file = "data/heights.dat");
