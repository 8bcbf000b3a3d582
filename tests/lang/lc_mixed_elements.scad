// Comprehension parts mixed with plain elements.
echo([1, for (i = [2:3]) i, 4, each [5, 6], if (true) 7, let (x = 8) x]);
echo([for (i = [0:1]) i, for (j = [5:6]) j]);
echo([[for (i = [0:1]) i], [each [2]]]);
echo(len([for (i = [0:99]) i]));
echo(concat([for (i = [0:1]) i], [for (j = [0:1]) -j]));
echo([for (i = [0:1]) undef]);
