// if/else in list comprehensions.
echo([for (i = [0:5]) if (i % 2) "odd" else "even"]);
echo([if (true) 1 else 2]);
echo([if (false) 1 else 2]);
echo([for (i = [0:3]) if (i < 2) i else each [i, i]]);
echo([for (i = [0:3]) if (i == 0) "zero" else if (i == 1) "one" else "many"]);
echo([for (i = [0:2]) if (i > 0) for (j = [0:i]) j else -1]);
