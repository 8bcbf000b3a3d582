// args: -D module(q)
// A define that is not valid syntax in a statement position.
echo(x);
x = 1;
module m() echo($d, y);
m();
