// Tail calls run as loops: depth 1,000,000.
function sum(n, acc = 0) = n == 0 ? acc : sum(n - 1, acc + n);
echo(sum(1000000));
function count(n) = n <= 0 ? "done" : count(n - 1);
echo(count(1000000));
