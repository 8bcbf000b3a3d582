// Probe: builtin rands seeds.
echo(rands(0, 1, 10, 123));
echo(rands(-5, 5, 6, -1));
echo(rands(0, 1, 3, 1e10));
echo(rands(0, 1, 3, 0.5));
echo(rands(1, 0, 3, 3));
echo(rands(0, 0, 2, 3));
echo(rands(0, 1/0, 2, 3));
