// search with odd arguments.
echo(search());
echo(search(1));
echo(search(undef, [1, 2]));
echo(search(1, undef));
echo(search(1, 5));
echo(search(1, [1], -1));
echo(search(1, [1], "a"));
echo(search([1, [2]], [1, 2, [2]]));
echo(search(true, [true, false]));
echo(search(1, [[1], [2]], 0, -1));
