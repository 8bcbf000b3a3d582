// Reassignment inside module bodies and blocks.
module m() {
  v = 1;
  v = 2;
  echo(v);
}
m();
for (i = [0:1]) {
  w = i;
  w = i * 100;
  echo(w);
}
function f() = let (a = 1, a = 2) a;
echo(f());
