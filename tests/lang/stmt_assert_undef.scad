// assert with an undef condition.
assert(undef, "undef condition");
