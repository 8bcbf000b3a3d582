// How function values are printed.
f = function(x) x * 2;
echo(f);
echo(function() 1);
echo(function(a, b = 2) a + b);
echo(function(x) function(y) x + y);
echo(function(v) [for (i = v) if (i > 0) i]);
echo(function(s) let (t = s) str(t, "!"));
echo(function(x) x ? "yes" : "no");
echo([function(x) x]);
echo(str(function(x) x));
echo(function(x) -x ^ 2 + !x);
echo(function(a) a[0].x);
echo(function(x) echo("hi") assert(x) x);
