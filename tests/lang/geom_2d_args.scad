// square, circle and polygon arguments.
square();
square(2);
square([1, 2], center = true);
square("a");
square([1, 2, 3]);
circle();
circle(1);
circle(d = 2);
circle(r = "x");
circle(r = -1);
polygon([[0, 0], [1, 0], [0, 1]]);
polygon(points = [[0, 0], [1, 0], [0, 1]], paths = [[0, 1, 2]]);
polygon();
polygon(points = "a");
polygon(points = [[0, 0], [1, 0], [0, 1]], paths = [[0, 1, 7]]);
echo("2d done");
