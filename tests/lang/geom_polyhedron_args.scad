// polyhedron arguments.
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], triangles = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
polyhedron();
polyhedron(points = "a", faces = [[0, 1, 2]]);
polyhedron(points = [[0, 0, 0]], faces = [[0, 1, 2]]);
polyhedron(points = [[0, 0], [1, 0], [0, 1]], faces = [[0, 1, 2]]);
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = [[0, 1, "x"]]);
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = 5, convexity = 2);
echo("polyhedron done");
