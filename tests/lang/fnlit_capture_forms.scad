// What function literals capture: reassigned names, let scopes, $ defaults, recursion through variables.
x = 1; f = function() x; x = 2; echo(f());
function mk() = let (y = 10) function() y; y = 99; echo(mk()());
f = function(a = $fn) a; echo(f(), let ($fn = 7) f());
g = function(n) n <= 0 ? [] : concat(g(n - 1), [n]); echo(g(5));
f = let (k = 3) function(x) x * k; k = 100; echo(f(2));
module m() { f = function() $children; echo(f()); } m() { cube(); cube(); }
f = function(x) function(y) function(z) [x, y, z]; echo(f(1)(2)(3));
echo((function(a, b) a + b)(b = 1, a = 2));
echo(function(x) x == 1);
f = function(f) f; echo(f(5), f(f)(6));
function f() = function() f; echo(f()()()());
