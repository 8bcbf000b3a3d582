// Comparison, equality, && and || precedence.
echo(1 < 2 == true);
echo(1 + 1 == 2);
echo(1 == 1 && 2 == 2);
echo(true || false && false);
echo((true || false) && false);
echo(false && true || true);
echo(1 < 2 < 3);
echo(3 > 2 > 1);
echo(1 == 1 == 1);
echo(2 == 2 != false);
echo(!1 == 0);
echo(!(1 == 0));
echo(1 <= 1 && 1 >= 1 && 1 != 2);
