projection(cut = true) sphere();
projection(true) cube();
projection(cut = 1) cube();
projection(cut = "") cube();
