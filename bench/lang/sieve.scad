// Prime sieve: trial division of every odd number by the primes found so far.
function is_prime(n, primes, i = 0) =
  i >= len(primes) || primes[i] * primes[i] > n ? true
  : n % primes[i] == 0 ? false
  : is_prime(n, primes, i + 1);
function sieve(limit, n = 3, primes = [2]) =
  n > limit ? primes
  : sieve(limit, n + 2, is_prime(n, primes) ? concat(primes, [n]) : primes);
p = sieve(30000);
echo(len(p), p[len(p) - 1]);
