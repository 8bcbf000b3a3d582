// An endless C-style comprehension stops at OpenSCAD's iteration limit.
echo("before");
x = [for (i = 0; true; i = i + 1) i];
echo(len(x));
echo("after");
