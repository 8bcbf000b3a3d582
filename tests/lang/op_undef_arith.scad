// undef in arithmetic.
u = undef;
echo(u + 1);
echo(1 - u);
echo(u * u);
echo(u / 2);
echo(u % 2);
echo(u ^ 2);
echo(-u);
echo(!u);
echo(u < 1);
echo(u == u);
echo([u] + [1]);
