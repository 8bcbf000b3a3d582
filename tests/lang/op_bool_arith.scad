// Booleans are not numbers in arithmetic.
echo(true + 1);
echo(false * 3);
echo(true - false);
echo(-false);
echo([true] + [1]);
echo(true / 1);
echo(true % 2);
echo(true ^ 2);
echo(true < 1, true > 0, false < 1);
