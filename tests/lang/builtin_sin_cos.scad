// Degree trig, exact at multiples of 30 and 45 degrees.
for (a = [0:15:360]) echo(a, sin(a), cos(a));
echo(sin(-90), cos(-180), sin(720), cos(1080), sin(-30));
echo(sin(1e10), cos(1e300));
echo(sin(1 / 0), cos(0 / 0));
echo(sin(0.5), cos(89.999));
echo(sin("a"), cos(undef), sin([30]), cos(true));
echo(sin(), cos(1, 2));
