// What function literals capture: reassigned names, let scopes, $ defaults, recursion through variables.
x1 = 1; f1 = function() x1; x1 = 2; echo(f1());
function mk() = let (y2 = 10) function() y2; y2 = 99; echo(mk()());
f3 = function(a = $fn) a; echo(f3(), let ($fn = 7) f3());
g4 = function(n) n <= 0 ? [] : concat(g4(n - 1), [n]); echo(g4(5));
f5 = let (k5 = 3) function(x) x * k5; k5 = 100; echo(f5(2));
module m6() { f = function() $children; echo(f()); } m6() { cube(); cube(); }
f8 = function(x) function(y) function(z) [x, y, z]; echo(f8(1)(2)(3));
echo((function(a, b) a + b)(b = 1, a = 2));
echo(function(x) x == 1);
f11 = function(f) f; echo(f11(5), f11(f11)(6));
function f12() = function() f12; echo(f12()()()());
