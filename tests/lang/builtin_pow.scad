echo(pow(2, 10), pow(2, 0.5), pow(2, -1), pow(0, 0), pow(-8, 1 / 3));
echo(pow(10, 308), pow(10, 309), pow(-2, 3));
echo(pow(2), pow(), pow(2, 3, 4));
echo(pow("2", 2), pow(2, "2"), pow(undef, 2));
echo(pow([2, 3], 2));
echo(pow(true, 2));
