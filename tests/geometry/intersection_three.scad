// intersection three
intersection() { cube(4, center = true); rotate([45, 0, 0]) cube(4, center = true); rotate([0, 45, 0]) cube(4, center = true); }
