// Vector indexing.
v = [10, 20, 30, 40];
echo(v[0], v[3], v[1 + 1]);
echo(v[1.7], v[1.2], v[0.999], v[-0.5]);
echo(v[4], v[-1], v[100]);
echo(v[1 / 0], v[-1 / 0], v[0 / 0]);
echo(v[true], v[false]);
echo(v["a"]);
echo(v[undef]);
echo(v[[0]]);
echo(v[[0:1]]);
echo([][0]);
m = [[1, 2], [3, 4]];
echo(m[1][0], m[0][5], m[5][0]);
