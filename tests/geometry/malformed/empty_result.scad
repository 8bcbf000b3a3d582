// nothing to export
// expect-exit: 1
// expect-stderr: Current top level object is empty.
cube(0);
