// A failing assert statement without a message.
x = 2;
assert(x == 3);
