intersection_for (i = [1]) cube(i);
intersection_for (i = []) cube();
intersection_for (i = [0 : 1], j = [0 : 1]) translate([i, j, 0]) cube();
