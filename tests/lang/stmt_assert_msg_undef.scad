// A failing assert whose message is undef.
assert([], undef);
