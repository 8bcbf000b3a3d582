// args: -D x=
// A define with an empty value.
echo(x);
x = 1;
module m() echo($d, y);
m();
