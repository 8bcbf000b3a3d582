// A form feed is not whitespace.
echo(1);
echo(3);
