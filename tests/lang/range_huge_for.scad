// A for statement over a huge range.
n = 0;
for (i = [0:1:1e12]) if (i == 0) echo("first");
echo("done");
