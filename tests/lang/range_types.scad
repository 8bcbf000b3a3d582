// Ranges with non-number parts.
echo([0:"a"]);
echo(["a":2]);
echo([0:undef:3]);
echo([true:3]);
echo([[1]:2]);
for (i = [0:"x"]) echo("never", i);
echo([for (i = [undef:2]) i]);
