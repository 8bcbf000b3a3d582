// args: -D a=1 -D a=2 -D b=a*10
echo(a, b);
