assert(true) cube();
assert(1 == 1, "fine");
assert(true) { cube(); sphere(); }
sphere();
