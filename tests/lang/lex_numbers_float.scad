// Decimal and exponent forms of number literals.
echo(1.5, .5, 5., 0.0, 00.25);
echo(1e3, 1E3, 1e+3, 1e-3, 1E-3, 1e03);
echo(1.e2, .1e1, 2.5e-1, 12.345e2);
echo(0.1, 0.2, 0.1 + 0.2);
echo(3.14159265358979);
echo(1.0000005, 1.000005, 1.00005);
echo(0e0, 0.e0, .0e0);
echo(5e-324, 2.2250738585072014e-308);
echo(1.7976931348623157e308);
echo(123.456e-10);
echo(-.5, -5.e-1);
