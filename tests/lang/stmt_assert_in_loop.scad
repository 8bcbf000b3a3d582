// A failing assert in the third iteration of a loop.
for (i = [0:3]) assert(i < 2, str("i=", i));
