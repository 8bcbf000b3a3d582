// An if block is its own scope.
x = 1;
if (true) { x = 2; echo("in if", x); }
echo("after if", x);
if (false) { } else { x = 3; echo("in else", x); }
echo(x);
{ y = 5; echo("in bare block", y); }
echo(y);
