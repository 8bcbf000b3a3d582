// Loop variables shadow outer names inside the loop body only.
i = "outer";
for (i = [1:2]) echo("loop", i);
echo("after", i);
for (i = [0:1]) { i = 10; echo("reassigned in body", i); }
for (a = [1], b = [a]) echo(a, b);
