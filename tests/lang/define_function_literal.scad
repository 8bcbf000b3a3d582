// args: -D f=function(x)x*x
echo(f(5));
echo(f);
