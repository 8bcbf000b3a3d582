// Recursion: tail calls run a million deep, endless recursion is detected.
function sum(n, acc = 0) = n == 0 ? acc : sum(n - 1, acc + n);
echo(sum(1000000));
function sum2(n, acc = 0) = n == 0 ? acc : let(m = n - 1) assert(m >= 0) sum2(m, acc + n);
echo(sum2(300000));
function count(n) = n <= 0 ? 0 : 1 + count(n - 1);
echo(count(2000));
function forever(n) = forever(n + 1) + 1;
echo(forever(0));
