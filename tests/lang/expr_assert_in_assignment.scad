// A failing assert expression in a top-level assignment.
x = assert(false, "in assignment") 1; echo(x);
