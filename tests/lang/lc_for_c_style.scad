// C-style for in a list comprehension: for (init; condition; update).
echo([for (i = 0; i < 5; i = i + 1) i]);
echo([for (i = 10; i > 0; i = i - 3) i]);
echo([for (i = 1; i < 100; i = i * 2) i]);
echo([for (i = 0; i < 0; i = i + 1) i]);
echo([for (i = 0; false; i = i + 1) i]);
echo([for (s = ""; len(s) < 4; s = str(s, "x")) s]);
echo([for (v = []; len(v) < 3; v = concat(v, [len(v)])) v]);
