// args: -D a=5 -D c=a+1 -D s="str"
a = 1;
b = 2;
echo(a, b, c, s);
a = 3;
