// The ^ operator.
echo(2 ^ 10, 2 ^ 0.5, 2 ^ -2);
echo(0 ^ 0, 0 ^ -1, (-8) ^ (1 / 3));
echo((-2) ^ 3, (-2) ^ 2);
echo(10 ^ 308, 10 ^ 309);
echo(1 ^ (1 / 0), (1 / 0) ^ 0);
echo([1, 2] ^ 2);
echo(2 ^ [1, 2]);
echo("a" ^ 2);
echo(true ^ 2);
echo(undef ^ 2);
