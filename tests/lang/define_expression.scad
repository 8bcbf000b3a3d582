// args: -D e=1+2*3 -D f=sqrt(16) -D g=true -D h=undef -D c=len(base)
base = [1, 2, 3, 4];
echo(e, f, g, h, c);
