// Arithmetic on nested vectors recurses element by element.
a = [[1, 2], [3, 4]];
echo(a + a, a - a, -a);
echo(a * 2, 2 * a, a / 2);
echo([[1, [2, 3]], 4] + [[10, [20, 30]], 40]);
echo([[1, 2], [3, 4]] + [[1], [1, 1, 1]]);
echo([[1, 2]] * [[3], [4]]);
echo([[[1]]] * 2);
echo([1, 2, 3] * [[1, 2, 3]]);
