// Plain recursive functions.
function fact(n) = n <= 1 ? 1 : n * fact(n - 1);
function fib(n) = n < 2 ? n : fib(n - 1) + fib(n - 2);
function gcd(a, b) = b == 0 ? a : gcd(b, a % b);
function pow2(n) = n == 0 ? 1 : 2 * pow2(n - 1);
echo(fact(5), fact(10), fact(20), fact(170), fact(171));
echo(fib(15));
echo(gcd(48, 18), gcd(17, 5));
echo(pow2(10), pow2(100));
function is_even(n) = n == 0 ? true : is_odd(n - 1);
function is_odd(n) = n == 0 ? false : is_even(n - 1);
echo(is_even(10), is_odd(7), is_even(7));
