assign(x = 2, y = 3) cube([x, y, 1]);
assign() sphere();
