// Function literals capture the scope they are created in.
function adder(n) = function(x) x + n;
add5 = adder(5);
add7 = adder(7);
echo(add5(1), add7(1));
base = 100;
f = function(x) x + base;
echo(f(1));
function counter_at(k) = let (m = k * 2) function() m;
echo(counter_at(3)(), counter_at(10)());
g = let (a = 1) function(x) let (b = 2) function(y) a + b + x + y;
echo(g(10)(20));
