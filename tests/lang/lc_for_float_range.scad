// Floating-point ranges: the number of steps is computed, not accumulated.
echo(len([for (i = [0:0.1:1]) i]));
echo([for (i = [0:0.1:1]) i]);
echo(len([for (i = [0:0.01:1]) i]));
echo([for (i = [1:-0.25:0]) i]);
echo([for (i = [0:1/3:2]) i]);
