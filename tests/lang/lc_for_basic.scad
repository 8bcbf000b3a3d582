// List comprehension: for over ranges, vectors and single values.
echo([for (i = [0:4]) i * i]);
echo([for (x = [3, 1, 2]) x + 1]);
echo([for (i = [0:-1]) i]);
echo([for (x = []) x]);
echo([for (x = 5) x]);
echo([for (x = undef) x]);
echo([for (x = true) x]);
echo([for (x = [[1, 2], [3, 4]]) x]);
echo([for (i = [1:3]) [i, i * 10]]);
echo([for (i = [0:2]) "s"]);
