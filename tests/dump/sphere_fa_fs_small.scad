sphere($fa = 0.001);
sphere($fs = 0);
sphere($fa = -1, $fs = -1);
