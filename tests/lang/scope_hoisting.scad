// Assignments in a scope are evaluated before its instantiations, in order.
echo("a is", a);
a = 5;
module m() {
  echo("in m, b is", b);
  b = 7;
}
m();
c = d + 1;
d = 10;
echo(c, d);
if (true) {
  echo("e is", e);
  e = "hoisted";
}
