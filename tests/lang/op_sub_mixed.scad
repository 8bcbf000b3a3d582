// Subtraction of mismatched types.
echo("x" - "y");
echo(false - true);
echo(undef - 1);
echo(1 - []);
echo([] - 1);
echo([1, 2, 3] - [1, 2]);
echo([[1]] - [[1], [2]]);
