echo(sqrt(16), sqrt(2), sqrt(0), sqrt(-0), sqrt(0.25));
echo(sqrt(-1));
echo(sqrt(1 / 0), sqrt(1e308));
echo(sqrt("4"), sqrt(undef), sqrt([4]), sqrt(true));
echo(sqrt());
