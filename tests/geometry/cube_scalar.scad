// cube scalar
// compare: counts
cube(5);
