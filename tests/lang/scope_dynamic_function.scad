// $ variables in functions, let and comprehensions.
function size() = $size;
function size_plus(n) = $size + n;
$size = 1;
echo(size(), size_plus(1));
echo(let ($size = 5) [size(), size_plus(1)]);
echo([for ($size = [10, 20]) size()]);
function wrap() = let ($size = 99) size();
echo(wrap(), size());
function rec(n) = n == 0 ? $size : let ($size = $size + 1) rec(n - 1);
echo(rec(3));
