// assert with named arguments.
assert(condition = false, message = "named");
