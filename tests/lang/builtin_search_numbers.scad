// search for numbers in vectors.
data = [1, 2, 3, 2, 1];
echo(search(2, data));
echo(search(2, data, 0));
echo(search(2, data, 1));
echo(search([2], data));
echo(search([2], data, 0));
echo(search([1, 3], data, 0));
echo(search(9, data));
echo(search([9], data));
echo(search(2, []));
echo(search([], data));
echo(search(2.0, [2, 2.0]));
