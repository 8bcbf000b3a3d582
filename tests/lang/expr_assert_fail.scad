// A failing assert expression stops evaluation with its message and a trace.
function check(x) = assert(x > 0, str("x must be positive, got ", x)) x;
echo("before");
echo(check(1));
echo(check(-2));
echo("not reached");
