// if filters in list comprehensions.
echo([for (i = [0:9]) if (i % 2 == 0) i]);
echo([for (i = [0:9]) if (i > 100) i]);
echo([if (true) 1]);
echo([if (false) 1]);
echo([if (1) "one", if (0) "zero", if ("") "empty", if ("s") "str"]);
echo([for (i = [0:5]) if (i > 1) if (i < 4) i]);
echo([for (x = [1, "a", undef, [2]]) if (is_num(x)) x]);
echo([1, if (true) 2, 3]);
