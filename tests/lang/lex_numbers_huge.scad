// Large and tiny values that stay finite as literals; overflow through arithmetic.
echo(1e308);
echo(1.7976931348623157e308);
echo(1e-400);
echo(-1e-400);
echo(1e308 * 10);
echo(-1e308 * 10);
echo(1e308 * 10 - 1e308 * 10);
echo(1e300 * 1e300 == 1e301 * 1e301);
echo(1e-300 * 1e-300);
x = 1e308 * 100;
echo(x, -x, x / x);
