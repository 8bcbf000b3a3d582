// .x .y .z on vectors and other values.
v = [1, 2, 3, 4];
echo(v.x, v.y, v.z);
echo([1].x, [1].y, [].x);
echo("abc".x);
echo(undef.x);
echo([[1, 2], [3, 4]].y.x);
echo(v.w);
echo(v.len);
r = [0:5];
echo(r.x);
