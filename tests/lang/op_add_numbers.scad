// Number addition and subtraction.
echo(1 + 2, 1.5 + 2.25, -1 + 1);
echo(0.1 + 0.2 == 0.3, 0.1 + 0.2);
echo(1e308 + 1e308);
echo(5 - 7, 0 - 0, -0 - 0);
echo(1e16 + 1, 1e16 + 2);
echo(1 / 3 + 1 / 3 + 1 / 3);
echo(123456 + 0.5, 1234567 + 0.5);
