// rands: count, range and determinism with a seed.
r = rands(0, 1, 5);
echo(len(r), min(r) >= 0, max(r) <= 1);
echo(rands(0, 10, 3, 42) == rands(0, 10, 3, 42));
echo(rands(5, 5, 3));
echo(rands(0, 1, 0));
echo(rands(0, 1, -1));
echo(len(rands(0, 1, 2.7)));
echo(rands(0, 1, "a"));
echo(rands());
echo(rands(0, 1));
echo(rands(undef, 1, 2));
x = rands(10, 0, 4, 1);
echo(len(x), min(x) >= 0, max(x) <= 10);
