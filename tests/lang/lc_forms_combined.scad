// Probe: lc forms combined.
x = [for (i = [0:9]) each [i, i]];
echo(len(x));
y = [for (a = 0, b = 1; a < 5; a = a + 1) each [a, b]];
echo(y);
z = [for (i = [0:2]) let (j = i) for (k = [0:j]) if (k % 2) k else -k];
echo(z);
echo([for (i = [0:3]) if (i % 2 == 0) if (i > 0) i else "inner-else"]);
echo([for (i = "ab", j = [1, 2]) str(i, j)]);
echo([for (i = [[1, 2], [3, 4]]) each i]);
echo([each each [[1]]]);
echo([for (x = [1:3]) for (y = [x:3]) if (x + y == 4) [x, y]]);
echo([for (i = [0:1]) function(x) x + i][1](10));
