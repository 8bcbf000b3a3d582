intersection_for (i = [0 : 1]) intersection_for (j = [0 : 1]) translate([i, j, 0]) cube(2);
intersection_for (i = [0 : 1]) { cube(i + 1); sphere(i + 1); }
