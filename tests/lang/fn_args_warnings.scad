// Too many arguments and unknown parameters to functions.
function f(a) = a;
echo(f(1, 2));
echo(f(b = 5));
echo(f(a = 1, a = 2));
echo(f(1, a = 3));
function none() = "none";
echo(none(1));
echo(none(x = 1));
