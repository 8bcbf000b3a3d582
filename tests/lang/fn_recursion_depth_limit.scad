// Non-tail recursion deep enough that OpenSCAD reports it.
function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(100));
echo(depth(1000000));
echo("after");
