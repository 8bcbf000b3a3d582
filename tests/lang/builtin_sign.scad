echo(sign(-3), sign(3), sign(0), sign(-0), sign(1e-300));
echo(sign(1 / 0), sign(-1 / 0), sign(0 / 0));
echo(sign([1]));
echo(sign("x"));
echo(sign(undef), sign(true));
echo(sign());
