// A function called at the bottom of a deep module recursion adds to the same depth budget.
function f(n) = n <= 0 ? 0 : 1 + f(n - 1);
module m(n) { if (n > 0) m(n - 1); else echo(f(10)); }
m(3000);
echo("3000 done");
m(3450);
echo("3450 done");
