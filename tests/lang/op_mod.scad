// The % operator follows C fmod: the sign of the dividend.
echo(7 % 3, -7 % 3, 7 % -3, -7 % -3);
echo(7.5 % 2, -7.5 % 2);
echo(5 % 0, 0 % 5, 0 % 0);
echo(1e20 % 7);
echo(5 % 1e-300);
echo(1 / 0 % 2, 2 % (1 / 0));
echo([7, 8] % 3);
echo(7 % [3]);
echo("a" % 2);
echo(true % 2);
echo(undef % undef);
