for (i = [0 : 2]) translate([i, 0, 0]) cube();
for (i = [0 : 0.5 : 1]) sphere(i);
