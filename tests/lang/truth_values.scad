// Truthiness of every kind of value in if, ternary, ! and &&.
values = [0, 1, -1, 0.0, 1e-300, "", " ", "0", [], [0], [[]], undef, true, false, [0:0], [1:0], 0 / 0, 1 / 0];
for (v = values) echo(v, v ? "truthy" : "falsy", !v);
if (0) echo("no"); else echo("0 is false");
if ("") echo("no"); else echo("empty string is false");
if ([]) echo("no"); else echo("empty vector is false");
if (undef) echo("no"); else echo("undef is false");
if ("false") echo("non-empty string is true");
f = function() 0;
echo(f ? "function truthy" : "function falsy");
