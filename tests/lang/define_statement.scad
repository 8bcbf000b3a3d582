// args: -D echo(9)
// A define that is a statement, not an assignment.
echo(x);
x = 1;
module m() echo($d, y);
m();
