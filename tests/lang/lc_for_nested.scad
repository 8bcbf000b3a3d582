// Nested comprehensions and comprehensions in comprehensions.
echo([for (i = [0:2]) [for (j = [0:i]) j]]);
echo([for (i = [0:2]) for (j = [0:1]) i * 10 + j]);
echo([for (row = [[1, 2], [3, 4]]) for (x = row) x]);
echo([for (i = [1:2]) [for (j = [1:2]) [for (k = [1:2]) i * 100 + j * 10 + k]]]);
flat = function(v) [for (a = v) each a];
echo(flat([[1, 2], [3], [], [4, 5, 6]]));
