// A string literal that never ends.
echo("fine");
echo("never closed);
echo("x");
