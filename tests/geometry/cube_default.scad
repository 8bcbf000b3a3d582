// cube default
// compare: counts
cube();
