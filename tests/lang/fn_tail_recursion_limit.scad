// Tail recursion: 1,000,000 levels pass, 2,000,000 hit the limit.
function f(n) = n == 0 ? 0 : f(n - 1);
echo(f(1000000));
echo(f(2000000));
echo("not reached");
