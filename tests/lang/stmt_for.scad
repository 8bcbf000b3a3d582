// for statements over vectors, ranges, strings and single values.
for (i = [1, "a", [2]]) echo(i);
for (i = [0:2]) echo("range", i);
for (c = "xyz") echo("char", c);
for (i = 7) echo("number", i);
for (i = undef) echo("undef", i);
for (i = []) echo("never");
for (i = [0:1], j = ["a", "b"]) echo(i, j);
for (i = [1:3]) for (j = [i:3]) echo(i, j);
for () echo("empty for");
for (i = [0:1]) { echo("block", i); echo("second", i); }
