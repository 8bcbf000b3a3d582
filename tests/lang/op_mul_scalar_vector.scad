// Scalar times vector and vector times scalar.
echo(2 * [1, 2, 3]);
echo([1, 2, 3] * 2);
echo(0.5 * [2, 4]);
echo(-1 * [1, [2, 3]]);
echo(2 * [[1, 2], [3, 4]]);
echo(3 * []);
echo([] * 3);
echo(2 * [1, "a", undef]);
echo([1, 2] / 2);
echo(2 / [1, 2]);
echo([2, 4] / 0);
