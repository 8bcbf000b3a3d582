// OpenSCAD 2021.01 stops non-tail function recursion a little above 8,590 levels (this form).
function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(8500));
echo(depth(8700));
echo("not reached");
