// Comprehensions in functions: flatten, reverse, zip, filter, accumulate.
function flatten(l) = [for (a = l) for (b = a) b];
function reverse(l) = [for (i = [len(l) - 1:-1:0]) l[i]];
function zip(a, b) = [for (i = [0:min(len(a), len(b)) - 1]) [a[i], b[i]]];
function cumsum(v) = [for (i = 0, s = v[0]; i < len(v); i = i + 1, s = s + (i < len(v) ? v[i] : 0)) s];
echo(flatten([[1, 2], [3, 4]]));
echo(reverse([1, 2, 3, 4]));
echo(zip([1, 2, 3], ["a", "b"]));
echo(cumsum([1, 2, 3, 4]));
echo(reverse([]));
