// for with several variables iterates the cartesian product, first variable outermost.
echo([for (i = [0:1], j = [0:2]) [i, j]]);
echo([for (a = ["x", "y"], b = [1, 2]) str(a, b)]);
echo([for (i = [1:3], j = [i:3]) [i, j]]);
echo([for (i = [0:1], j = [], k = [0:1]) [i, j, k]]);
echo([for (a = [1, 2], b = [10, 20], c = [100]) a + b + c]);
