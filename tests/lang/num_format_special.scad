// inf and nan print as inf, -inf and nan.
echo(1 / 0, -1 / 0, 0 / 0, -(0 / 0), sqrt(-1), ln(-1));
echo([1 / 0, 0 / 0], str(1 / 0, 0 / 0));
echo(1 / 0 - 1 / 0);
echo(acos(2));
