// Iterating ranges in statements.
for (i = [0:3]) echo(i);
for (i = [0:2:7]) echo("step2", i);
for (i = [0:0.25:1]) echo("quarter", i);
for (i = [3:-1:0]) echo("down", i);
for (i = [0:-1:3]) echo("never", i);
for (i = [1:1]) echo("single", i);
for (i = [0:0.1:0.3]) echo("tenth", i);
for (i = [-2:2]) echo("neg", i);
