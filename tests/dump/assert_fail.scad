cube();
assert(false, "boom") sphere();
cylinder();
