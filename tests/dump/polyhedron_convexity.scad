polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = [[0, 1, 2]], convexity = 4);
polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], 7);
