// Non-tail recursion a few thousand levels deep works.
function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(1000));
echo(depth(3000));
function build(n) = n == 0 ? [] : concat(build(n - 1), [n]);
echo(len(build(1000)));
