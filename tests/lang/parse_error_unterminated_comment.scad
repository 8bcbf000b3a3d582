// A block comment that never ends.
echo(1);
/* starts here
echo(2);
