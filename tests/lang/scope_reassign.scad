// A reassigned name keeps its first position and takes the last value, with a warning.
x = 1;
echo("x", x);
y = x * 10;
x = 2;
echo("y", y);
z = "first";
z = "second";
z = "third";
echo(z);
