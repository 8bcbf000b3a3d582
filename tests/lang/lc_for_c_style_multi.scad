// C-style for with several variables: updates see the previous values.
echo([for (a = 0, b = 1; a < 50; a = b, b = a + b) a]);
echo([for (i = 0, j = 10; i < j; i = i + 1, j = j - 1) [i, j]]);
echo([for (i = 0, acc = 0; i <= 5; i = i + 1, acc = acc + i) acc]);
echo([for (i = 0, s = "a"; i < 3; i = i + 1) s]);
echo([for (i = 0; i < 3; i = i + 1) for (j = [0:i]) j]);
