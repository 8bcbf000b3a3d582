// children(i), children([i, j]) and children([a:b]).
module pick() {
  echo("n", $children);
  children(0);
  children(2);
  children([1, 0]);
  children([0:1]);
  children(1.5);
}
pick() { echo("zero"); echo("one"); echo("two"); }
module bad() {
  children(5);
  children(-1);
  children("a");
  children([7]);
  children(undef);
}
bad() { echo("only"); }
