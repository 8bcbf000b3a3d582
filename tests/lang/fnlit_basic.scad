// Function literals are values.
sq = function(x) x * x;
echo(sq(4), sq(-1.5));
add = function(a, b) a + b;
echo(add(2, 3), add("a", 1));
k = function() 42;
echo(k());
echo((function(x) x + 1)(1));
echo(is_function(sq), is_function(1), is_function(undef));
echo(sq(), add(1));
v = [function(x) x + 1, function(x) x * 2];
echo(v[0](10), v[1](10));
