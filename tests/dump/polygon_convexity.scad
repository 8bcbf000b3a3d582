polygon([[0, 0], [1, 0], [0, 1]], convexity = 3);
polygon([[0, 0], [1, 0], [0, 1]], undef, 5);
