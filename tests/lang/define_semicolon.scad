// args: -D x=1;y=2
// A define holding two assignments.
echo(x);
x = 1;
module m() echo($d, y);
m();
