// A failing assert at the bottom of a non-tail recursion: the trace.
function f(n) = n == 0 ? assert(false, "bottom") 0 : 1 + f(n - 1); echo(f(3));
