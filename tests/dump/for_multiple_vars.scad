for (i = [0 : 1], j = [0 : 1]) translate([i, j, 0]) cube();
