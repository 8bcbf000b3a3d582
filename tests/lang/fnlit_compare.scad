// Comparing function values.
f = function(x) x;
g = f;
h = function(x) x;
echo(f == g, f == h, f != h);
echo(f == 1, f == undef);
echo(f < g);
