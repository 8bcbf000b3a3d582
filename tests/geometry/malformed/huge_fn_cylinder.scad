// openscad hangs on this; scadform caps the fragment count at 10000 with a warning and renders
// expect-exit: 0
// expect-stderr: capped at 10000
cylinder(h = 1, r = 1, $fn = 1e9);
