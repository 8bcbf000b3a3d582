// args: -D x=5 -D y=6
// -D assignments are appended after the file: they override and are hoisted like any other.
x = 1;
echo("x", x);
y = x + 1;
echo("y", y);
