// Empty arguments between commas are accepted and skipped.
echo(1, , 2);
echo(, 1);
function f(a, b) = [a, b];
echo(f(1, , 2));
echo(f(, 5));
echo(str(, "x", , "y"));
echo(1, , , 2);
