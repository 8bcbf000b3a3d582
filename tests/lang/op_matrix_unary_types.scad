// Unary operators and indexing on every value type.
vals = [undef, true, false, 0, 2, "", "s", [], [1, 2], [0:2], function(x) x];
for (a = vals) echo(a, -a, !a, +a, a[0], a[1], a.x, a ? 1 : 0);
