polyhedron();
polyhedron(points = [[0, 0, 0]]);
