// Valid statements first, the error far down: nothing runs.
echo(1);
echo(2);
echo(3);
a = 4;
b = 5;
module m() { echo("m"); }
m();

function f(x) = x +;
echo(f(1));
