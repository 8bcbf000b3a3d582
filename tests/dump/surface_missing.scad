surface("data/missing.dat");
surface();
