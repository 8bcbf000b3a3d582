echo(i1);
echo(i2,
 i3);
