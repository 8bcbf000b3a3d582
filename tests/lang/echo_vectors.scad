// Vector formatting.
echo([]);
echo([[]]);
echo([1, [2, [3, []]]]);
echo([1.5, -0, 1 / 0, 0 / 0]);
echo([true, false, undef]);
echo(["s", 1]);
echo([[1, 2], [3, 4]]);
echo([[0:2], [0:0.5:1]]);
v = [for (i = [0:20]) i];
echo(v);
