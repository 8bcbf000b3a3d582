// Multiplication of mismatched types.
echo("a" * 2);
echo(2 * "a");
echo(true * 2);
echo(undef * 2);
echo([1, 2] * "a");
echo([0:3] * 2);
echo("ab" * [1, 2]);
echo(undef * undef);
echo(false * [1]);
