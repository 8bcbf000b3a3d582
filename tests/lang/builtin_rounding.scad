// floor, ceil and round.
echo(floor(1.5), floor(-1.5), floor(2), floor(-0.1));
echo(ceil(1.5), ceil(-1.5), ceil(2), ceil(-0.1));
echo(round(1.5), round(2.5), round(-1.5), round(-2.5), round(0.49999), round(-0.5));
echo(floor(1e20 + 0.5), round(1 / 0), ceil(0 / 0));
echo(floor("a"), ceil(undef), round([1.5]));
echo(floor(), round(1, 2));
echo(round(true));
