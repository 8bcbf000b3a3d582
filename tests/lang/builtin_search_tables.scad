// search in tables, with index_col_num.
t = [["a", 1], ["b", 2], ["c", 3], ["a", 4]];
echo(search("a", t));
echo(search("a", t, 0));
echo(search(["a"], t, 0));
echo(search("abc", t));
echo(search(2, t, 1, 1));
echo(search([1, 4], t, 0, 1));
echo(search(3, t, 0, 1));
echo(search("a", t, 0, 5));
echo(search([["a", 1]], [[["a", 1], 9]]));
echo(search("c", [["x", "c"], ["c", "x"]], 0, 1));
