// Vector times vector is the dot product when both hold numbers and have equal length.
echo([1, 2, 3] * [4, 5, 6]);
echo([1, 0] * [0, 1]);
echo([] * []);
echo([1, 2] * [1, 2, 3]);
echo([1, 2, 3] * [1, 2]);
echo([1, "a"] * [1, 2]);
echo([1, undef] * [1, 2]);
echo([0.5, 0.25] * [4, 8]);
echo([1e308, 1e308] * [10, 10]);
echo([true, false] * [1, 1]);
