// Comprehension variables shadow outer names and do not leak.
i = 100;
echo([for (i = [0:2]) i], i);
echo([for (j = [0:2]) i + j]);
echo([for (i = [0:1]) [for (i = [5:6]) i]]);
x = 1;
echo([let (x = x + 1) x], x);
echo([for (i = [0:1]) let (i = i * 10) i]);
