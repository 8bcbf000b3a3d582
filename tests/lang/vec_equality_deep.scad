// Deep equality of nested values.
a = [1, [2, [3, "x", [true, undef]]]];
b = [1, [2, [3, "x", [true, undef]]]];
c = [1, [2, [3, "x", [true, false]]]];
echo(a == b, a == c, a != c);
echo([[0:2]] == [[0:2]]);
echo([1, 2, 3] == [1, 2, 3.0000001]);
echo([-0] == [0]);
f = function(x) x;
echo([f] == [f]);
