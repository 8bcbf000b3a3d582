// Parenthesised comprehension bodies.
echo([for (i = [0:2]) (i)]);
echo([for (i = [0:1]) (for (j = [0:1]) [i, j])]);
echo([for (i = [0:1]) (if (i) "odd")]);
echo([for (i = [0:1]) (each [i, i])]);
echo([for (i = [0:1]) ((let (k = i * 2) k))]);
echo([if (true) (for (i = [0:1]) i)]);
echo([let (a = 1) (each [a, a])]);
