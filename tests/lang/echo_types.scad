// Every type of value in echo.
echo(undef, true, false, 0, -1.5, "s", [], [0:2]);
f = function(x, y = 2) x + y;
echo(f);
echo([f, [f]]);
echo(version());
