// intersection sphere cube
intersection() { cube(3, center = true); sphere(2, $fn = 20); }
