for (i = [0]) cube(i + 1);
for (i = 3) cube(i);
