// Invalid UTF-8 inside a string literal.
echo("bad:Ã(:end");
echo(len("â‚"));
echo("ok");
