// A literal beyond the double range.
echo("before");
echo(1e309);
echo("after");
