// A function literal recurses through a parameter or a named function.
fact = function(f, n) n <= 1 ? 1 : n * f(f, n - 1);
echo(fact(fact, 5), fact(fact, 10));
function apply(f, n) = f(n);
echo(apply(function(n) n * 2, 21));
fib = function(n) n < 2 ? n : fib(n - 1) + fib(n - 2);
echo(fib(10));
