// A failing assert at the bottom of a tail recursion: the trace.
function f(n) = n == 0 ? assert(false, "bottom") 0 : f(n - 1); echo(f(3));
