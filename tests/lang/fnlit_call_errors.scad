// Calling things that are not functions.
x = 5;
echo(x(1));
s = "str";
echo(s());
u = undef;
echo(u());
v = [1];
echo(v(0));
echo(undefined_function_name(3));
echo((1 + 2)(3));
