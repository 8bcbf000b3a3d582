// Deep non-tail recursion: fib(22) makes about 57,000 calls.
function fib(n) = n < 2 ? n : fib(n - 1) + fib(n - 2);
echo(fib(22));
