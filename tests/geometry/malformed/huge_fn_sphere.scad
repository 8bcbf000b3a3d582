// openscad hangs on this; scadform caps fragments at 10000 and refuses a sphere that would
// need more than 4000000 vertices
// expect-exit: 1
// expect-stderr: WARNING: $fn
// expect-stderr: ERROR: sphere() would need
sphere(1, $fn = 1e9);
