// A binary operator without its right side.
x = 1 * ;
