echo("hello");
echo(a = 1, b = [1, 2]) cube();
echo();
cube();
