// args: -D x=y -D y=3
// Defines that refer to each other.
echo(x);
x = 1;
module m() echo($d, y);
m();
