// Scope probes: module-local shadowing, let shadowing a parameter, circular assignments.
x = 1;
module m() { x = 2; }
m();
echo(x);
function f(x) = let (x = x + 1) x;
echo(f(1));
a = b;
b = a;
echo(a, b);
c = 1;
function c() = c;
echo(c());
