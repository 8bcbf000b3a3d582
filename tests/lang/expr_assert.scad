// assert expressions that pass evaluate to their body.
echo(assert(true) 5);
echo(assert(1 == 1, "message") "ok");
echo(assert(true));
echo(assert([1]) "list is true");
function safe_sqrt(x) = assert(x >= 0, "negative") sqrt(x);
echo(safe_sqrt(16));
