echo(abs(-3), abs(3), abs(0), abs(-0), abs(-2.5));
echo(abs(-1e308), abs(-1 / 0), abs(0 / 0));
echo(abs([1, -2]));
echo(abs("a"));
echo(abs(undef));
echo(abs(true));
echo(abs());
echo(abs(1, 2));
