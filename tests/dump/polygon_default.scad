polygon();
polygon(points = []);
