// each flattens one level of a vector, range or string.
echo([each [1, 2, 3]]);
echo([0, each [1, 2], 3]);
echo([each [[1, 2], [3]]]);
echo([each [0:3]]);
echo([each "abc"]);
echo([each []]);
echo([each 5]);
echo([each undef]);
echo([each true]);
echo([for (i = [0:2]) each [i, -i]]);
echo([each [for (i = [0:2]) i]]);
echo([each each [[1, [2]]]]);
