for (i = [0:1]) !cube(i + 1);
