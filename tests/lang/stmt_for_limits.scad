// for over bad or huge ranges.
for (i = [0:0.0001:1000]) if (i == 0) echo("iterating");
for (i = [0:1:20000000]) if (i == 0) echo("never");
echo("after");
