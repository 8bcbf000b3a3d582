polyhedron(points = "x", faces = 3);
polyhedron(points = [[0, 0, 0], [1, 0]], faces = [[0, 1, 5]]);
polyhedron(points = [[0.5, 1e-7, 1e20]], faces = [[0]], convexity = "a");
