// for over every kind of value.
for (x = [0:0]) echo("range", x);
for (x = "") echo("never: empty string");
for (x = true) echo("bool", x);
for (x = 1.5) echo("number", x);
for (x = function() 1) echo("function", x);
for (x = [[1, 2]]) echo("vector", x);
for (x = [undef]) echo("undef element", x);
