echo(norm([3, 4]), norm([1, 1, 1]), norm([]), norm([0, 0]));
echo(norm([1]), norm([-5]), norm([1, 2, 3, 4, 5]));
echo(norm(5));
echo(norm("abc"));
echo(norm([1, "a"]));
echo(norm([[1, 2], [3, 4]]));
echo(norm(undef), norm());
echo(norm([1e200, 1e200]));
