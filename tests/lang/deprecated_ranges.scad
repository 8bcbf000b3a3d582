// DEPRECATED: a range with begin > end and no step.
r = [3:1];
echo(r);
for (i = [2:0]) echo(i);
echo([for (i = [1:0]) i]);
echo([3:1:1]);
