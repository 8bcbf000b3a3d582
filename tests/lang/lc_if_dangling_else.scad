// The else binds to the nearest if.
echo([for (i = [0:3]) if (i > 0) if (i > 1) "big" else "small"]);
echo([for (i = [0:3]) if (i > 0) (if (i > 1) "big") else "zero"]);
echo([if (true) if (false) "a" else "b"]);
echo([if (false) if (true) "a" else "b"]);
