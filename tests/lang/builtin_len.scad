echo(len([1, 2, 3]), len([]), len([[1, 2]]), len("abc"), len(""), len("é€😀"));
echo(len(5));
echo(len(undef));
echo(len(true));
echo(len([0:10]));
echo(len(function(x) x));
echo(len());
echo(len([1], [2]));
