// A character that is not a token.
echo(1);
x = 3 @ 4;
