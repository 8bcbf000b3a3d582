// A failing assert whose message is a vector.
assert(false, [1, "a"]);
