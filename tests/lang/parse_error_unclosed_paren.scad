// A call whose parenthesis is never closed.
echo("before");
echo(1, 2;
echo("after");
