// an empty operand empties an intersection
intersection() { cube(1); cube(0); }
