// a 2D top level cannot become an STL
// expect-exit: 1
// expect-stderr: Current top level object is not a 3D object.
square(1);
