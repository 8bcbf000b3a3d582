// Tail calls through both branches of the conditional, let and nested conditionals.
function a(n) = n > 0 ? a(n - 1) : "a done";
function b(n) = n <= 0 ? "b done" : b(n - 1);
function c(n, acc) = n == 0 ? acc : let (m = n - 1) c(m, acc + 1);
function d(n) = n > 100000 ? (n > 200000 ? d(n - 1) : d(n - 2)) : n;
echo(a(300000));
echo(b(300000));
echo(c(300000, 0));
echo(d(300000));
