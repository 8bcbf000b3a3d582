// assert with named arguments in the other order.
assert(message = "named first", condition = false);
