// sphere arguments.
sphere();
sphere(1);
sphere(r = 2);
sphere(d = 4);
sphere(r = 1, d = 4);
sphere("a");
sphere(r = -1);
sphere(r = [1]);
sphere(1, $fn = 8);
sphere(1, 2);
sphere(radius = 3);
echo("sphere done");
