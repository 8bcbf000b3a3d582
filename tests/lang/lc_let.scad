// let inside list comprehensions.
echo([for (i = [1:4]) let (sq = i * i) sq]);
echo([for (i = [1:3]) let (a = i, b = a * 2, c = b + 1) [a, b, c]]);
echo([let (x = 5) x, let (x = 6) x]);
echo([let (v = [1, 2, 3]) each v]);
echo([let (n = 3) for (i = [0:n - 1]) i]);
echo([for (i = [0:2]) let (j = i) if (j > 0) j]);
echo([let (a = 1, a = 2) a]);
