// Element-count limits of ranges in comprehensions (1,000,000), statements (10,000,000), each, intersection_for, children, and huge/tiny bounds.
echo(len([for (i = [0:1000000]) 0]));
echo(len([for (i = [0:999999]) 0]));
for (i = [0:10000000]) if (i == 0) echo("s");
for (i = [0:9999999]) if (i == 9999999) echo("last");
intersection_for (i = [0:1e7]) if (i == 0) echo("i");
echo(len([each [0:1e7]]));
echo(len([each [0:999999]]));
echo(len(concat([0:1e7])));
module m() echo($children); m() for (i = [0:2000000]) cube();
echo([for (i = [0:1:1e300]) i][0]);
echo([for (i = [1e300:1:1e300]) i]);
echo([for (i = [1e16:1:1e16 + 3]) i]);
echo([for (i = [0:1e-20:1e-19]) i]);
echo(len([for (a = [0:999], b = [0:999]) 0]));
echo(len([for (a = [0:1999], b = [0:999]) 0]));
