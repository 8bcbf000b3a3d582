// Negative zero prints as 0.
echo(-0, 0 * -1, -0.0, 1 / (1 / 0) * -1);
echo([-0, -0.0]);
echo(str(-0));
echo(-1e-400);
echo(round(-0.4), ceil(-0.5), -0 == 0);
echo(1 / -0);
