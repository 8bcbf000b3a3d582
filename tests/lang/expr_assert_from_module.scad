// A failing assert in a function called from a module inside a transform.
function f(x) = assert(is_num(x), "need number") x; module m() echo(f("s")); translate([1,0,0]) m();
