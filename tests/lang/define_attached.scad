// args: -Dx=8
// -D attached to its value.
echo(x);
x = 1;
module m() echo($d, y);
m();
