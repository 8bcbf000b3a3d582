// Builtins near the limits of a double.
echo(exp(709), exp(710));
echo(pow(2, 1023), pow(2, 1024), pow(2, -1074), pow(2, -1075));
echo(sqrt(1e-320));
echo(norm([1e308, 1e308]));
echo(ln(1e-320), log(1e-320));
echo(floor(-1e308), round(1e308));
echo(max([for (i = [0:999]) i]), min([for (i = [0:999]) -i]));
