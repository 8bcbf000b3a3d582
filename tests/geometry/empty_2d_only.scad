// a 2D top-level object cannot be exported as STL
square(1);
