for (i = []) cube();
for (i = [1 : 0]) cube();
cube();
