// rands with a seed gives OpenSCAD's sequence.
echo(rands(0, 1, 3, 0));
echo(rands(0, 100, 4, 42));
echo(rands(-1, 1, 2, 7.5));
echo(rands(0, 10, 1, 1));
