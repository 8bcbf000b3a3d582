intersection() { cube(2); sphere(1.5); }
intersection();
