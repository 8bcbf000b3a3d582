// Vector literals of every element type.
echo([]);
echo([1]);
echo([1, 2, 3]);
echo([1, "a", true, undef, [2]]);
echo([[]]);
echo([[], []]);
echo([[1, 2], [3, 4], [5, 6]]);
echo([[[[[1]]]]]);
echo([0:2], [[0:2]]);
echo([function(x) x]);
echo([1, [2, [3, [4, [5]]]]]);
echo(len([1, 2, 3]), len([]), len([[]]));
