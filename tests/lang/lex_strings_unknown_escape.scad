// Backslash followed by a character that is not an escape.
echo("\q");
echo("\a\b\f\v");
echo("\0");
echo("\ ");
echo("\'");
echo(len("\q"));
