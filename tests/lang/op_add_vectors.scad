// Vector addition and subtraction, element-wise and truncating to the shorter operand.
echo([1, 2, 3] + [10, 20, 30]);
echo([1, 2, 3] - [1, 1, 1]);
echo([1, 2] + [10, 20, 30]);
echo([1, 2, 3] + [10]);
echo([] + [1, 2]);
echo([] - []);
echo([[1, 2], [3, 4]] + [[10, 20], [30, 40]]);
echo([[1, 2], 3] + [[10, 20], 30]);
echo([1, "a"] + [2, 3]);
echo([1, 2] + [[3], 4]);
echo([1, undef] + [1, 2]);
echo(-[1, -2, [3, -4]]);
