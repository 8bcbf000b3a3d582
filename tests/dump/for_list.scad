for (v = [[1, 0, 0], [0, 1, 0]]) translate(v) cube();
for (s = "ab") echo(s);
