// a tiny $fa/$fs on a huge radius: capped, then refused for its vertex count
// expect-exit: 1
// expect-stderr: ERROR: sphere() would need
sphere(1e6, $fa = 0.01, $fs = 0.01);
