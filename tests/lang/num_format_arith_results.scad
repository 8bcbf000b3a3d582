// Formatting of results that are not exactly representable.
echo(0.1 * 3, 0.7 + 0.1, 4.35 * 100, 1.1 * 1.1, 1 - 0.9, 100 * 1.1);
echo(sqrt(2) * sqrt(2), pow(10, -5), 3 * (1 / 3), 1e15 + 0.3, 1e-15 * 3);
echo([for (i = [1:12]) 1 / i]);
echo([for (i = [1:10]) i * 0.1]);
echo([for (i = [0:8]) pow(7, i)]);
