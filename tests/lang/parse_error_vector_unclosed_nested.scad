// Nested vectors, one bracket short.
v = [[1, 2], [3, 4];
