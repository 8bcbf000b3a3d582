// A range whose begin is above its end and has no step is swapped, with a deprecation message.
for (i = [3:0]) echo(i);
echo([for (i = [5:2]) i]);
echo([for (i = [2:5]) i]);
echo([for (i = [5:1:2]) i]);
echo([for (i = [2:-1:5]) i]);
