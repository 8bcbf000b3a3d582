polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = [[0, 1, 2]], triangles = [[2, 1, 0]]);
polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles = [[0, 1, 2]], convexity = 2);
