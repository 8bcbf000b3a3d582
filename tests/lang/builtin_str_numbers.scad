// str() of numbers uses the same formatting as echo.
echo(str(0.1), str(1 / 3), str(1e6), str(1e-6), str(123456789), str(1.5e300));
echo(str(-0), str(0 / 0), str(-1 / 0));
echo(str([0.1, 1 / 3]), str([0:0.1:0.3]));
echo(str(2 / 3, "|", 1e21, "|", 100000));
