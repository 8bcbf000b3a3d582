echo("invalid utf8 in code");
x = ÿþ;
