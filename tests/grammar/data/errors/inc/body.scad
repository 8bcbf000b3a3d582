cube();
x = [1, 2
