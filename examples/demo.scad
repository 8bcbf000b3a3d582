// scadform demo: the OpenSCAD language at work (run by `make demo`).
// Modules, recursion, list comprehensions, function values, $ variables and echo.

// --- numbers and recursion
function fib(n) = n < 2 ? n : fib(n - 1) + fib(n - 2);
function fact(n, acc = 1) = n <= 1 ? acc : fact(n - 1, acc * n);  // tail call: a loop
echo(fibonacci = [for (i = [0:12]) fib(i)]);
echo(factorial_20 = fact(20), sum_to_a_million = let(n = 1e6) n * (n + 1) / 2);

// --- list comprehensions: primes, quicksort, flattening
function is_prime(n) = n > 1 && len([for (d = [2:max(2, floor(sqrt(n)))]) if (d < n && n % d == 0) d]) == 0;
primes = [for (i = [2:60]) if (is_prime(i)) i];
echo(primes = primes);

function qsort(v) = len(v) <= 1 ? v : let(p = v[floor(len(v) / 2)])
  concat(qsort([for (x = v) if (x < p) x]), [for (x = v) if (x == p) x], qsort([for (x = v) if (x > p) x]));
echo(sorted = qsort([31, 4, 15, 92, 65, 35, 89, 79, 32, 38, 46, 26]));
echo(flat = [for (row = [[1, 2], [3], [4, 5, 6]]) each row]);
echo(squares = [for (i = 0, s = 1; i < 6; i = i + 1, s = s * 2) [i, s]]);

// --- function values
function compose(outer, inner) = function(x) outer(inner(x));
inc = function(x) x + 1;
twice = function(x) 2 * x;
echo(compose_inc_twice_5 = compose(inc, twice)(5), map = [for (fn = [inc, twice, compose(twice, inc)]) fn(10)]);

// --- strings
function join(v, sep = ", ", i = 0, acc = "") =
  i >= len(v) ? acc : join(v, sep, i + 1, str(acc, i > 0 ? sep : "", v[i]));
echo(join(["cube", "sphere", "cylinder"], " + "), chr([83, 67, 65, 68]), len("héllo"));

// --- modules, children and dynamic $ variables
module tower(levels, size = 10) {
  echo(str("level ", $level, ": size ", size, ", inside '", parent_module(0), "'"));
  cube([size, size, 2], center = true);
  if (levels > 1)
    translate([0, 0, 2]) tower(levels - 1, size * 0.7, $level = $level + 1);
}
$level = 1;
tower(4);

module row(n, gap = 12) {
  for (i = [0:n - 1]) translate([i * gap, 0, 0]) children(i % $children);
  echo(row_of = n, distinct_children = $children);
}
row(5) { sphere(4, $fn = 12); cylinder(h = 6, r = 3, center = true); }

// --- assertions guard inputs
function safe_sqrt(x) = assert(x >= 0, "negative input") sqrt(x);
echo(safe_sqrt_2 = safe_sqrt(2));
