// Arithmetic that produces and propagates inf and nan.
inf = 1 / 0; nan = 0 / 0;
echo(inf, -inf, nan, -nan);
echo(inf + 1, inf - inf, inf * 0, inf / inf, -inf * -inf);
echo(nan + 1, nan * 0, 0 * nan);
echo(inf > nan, inf == inf + 1);
echo([inf, nan, -inf]);
echo(inf % 2, 2 % inf, -2 % inf);
echo(max(nan, 1), min(1, nan), max(inf, nan));
echo(abs(-inf), abs(nan), sign(nan), sign(-inf));
echo(floor(inf), ceil(-inf), round(nan));
echo(str(inf), str(nan), str(-inf));
