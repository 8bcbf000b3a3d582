x = "\x41\q";
echo(x);
