// A module body that is never closed.
echo("before");
module m() {
  echo("in m");
m();
