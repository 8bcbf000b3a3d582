// Where a number ends and an identifier begins.
1e = 10;
2x = 20;
3d = 30;
e1 = 40;
_1 = 50;
echo(1e, 2x, 3d, e1, _1);
echo(1e2);
0x10 = 7;
echo(0x10);
