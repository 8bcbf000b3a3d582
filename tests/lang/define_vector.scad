// args: -D v=[1,2,3] -D r=[0:2:6]
echo(v, len(v));
echo(r);
echo([for (i = r) i]);
