// Ordinary names are lexically scoped.
a = 1;
module m() { echo("m sees a", a); }
module n() { a = 2; m(); echo("n has a", a); }
n();
function f() = a;
function g() = let (a = 3) f();
echo(g());
module outer() {
  b = "outer b";
  module inner() { echo("inner sees", b); }
  inner();
}
outer();
