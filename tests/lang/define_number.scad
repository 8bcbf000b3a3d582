// args: -D x=3
echo(x);
echo(x * 2);
