for (a = [0:45:360]) echo(a, tan(a));
echo(tan(30), tan(60), tan(-45), tan(89), tan(91));
echo(tan(1 / 0), tan("a"), tan(undef));
echo(tan());
