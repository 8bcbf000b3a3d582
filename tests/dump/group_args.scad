group(1, a = 2) cube();
render(foo = 1) cube();
projection(1, 2, 3) cube();
