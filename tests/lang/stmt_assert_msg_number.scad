// A failing assert whose message is a number.
assert(false, 5);
