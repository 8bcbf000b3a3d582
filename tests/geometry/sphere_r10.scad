// sphere r10
// compare: counts
sphere(10);
