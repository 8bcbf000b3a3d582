// assert with more arguments than it takes.
assert(false, "a", "b");
