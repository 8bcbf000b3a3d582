polygon(points = "abc");
polygon(points = [[0, 0], [1, 0], [0, 1]], paths = "x");
polygon([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], 3, 4);
