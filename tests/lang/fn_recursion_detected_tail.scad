// Endless tail recursion hits the iteration limit.
function f(n) = f(n + 1);
echo("before");
echo(f(0));
echo("after");
