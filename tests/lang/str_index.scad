// String indexing by code point.
s = "hello";
echo(s[0], s[4], s[5], s[-1]);
echo(s[1.5], s[true]);
echo(s["a"]);
echo(""[0]);
u = "aé€😀b";
echo(u[0], u[1], u[2], u[3], u[4], u[5]);
echo(len(u));
echo([for (i = [0:len(u) - 1]) u[i]]);
echo(s.x, s.y);
