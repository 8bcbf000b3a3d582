// Unary minus against ^, and ^ associativity.
echo(-2^2);
echo((-2)^2);
echo(2^3^2);
echo((2^3)^2);
echo(2^-1);
echo(-2^-2);
echo(!true^2);
echo(2^2*3, 3*2^2);
echo(-3^3, --3, - -3, -+-3);
echo(+-2^2);
echo(2^0.5^2);
