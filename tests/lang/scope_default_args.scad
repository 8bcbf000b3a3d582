// Default argument values are evaluated in the definition's scope, arguments in the caller's.
x = "global x";
function f(a = x) = a;
module m(a = x) echo("m default", a);
module caller() {
  x = "caller x";
  echo(f());
  echo(f(x));
  m();
  m(x);
}
caller();
function g(a, b = a + 1) = [a, b];
echo(g(1), g(a = 5), g(b = 0, a = 1));
