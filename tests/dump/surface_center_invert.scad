surface("data/heights.dat", center = true);
surface("data/heights.dat", invert = true);
surface("data/heights.dat", true, 5, invert = true);
surface(file = "data/heights.dat", center = 1, invert = "yes");
