// A failing assert inside a module prints the module trace.
module check(x) { assert(x > 0, "must be positive"); echo("ok", x); }
module outer() check(-1);
check(1);
outer();
echo("not reached");
