// Tail-recursive sum over a 200,000-element vector.
v = [for (i = [0:199999]) i % 1000];
function sum(v, i = 0, acc = 0) = i >= len(v) ? acc : sum(v, i + 1, acc + v[i]);
echo(sum(v));
