// Probe: builtin search more.
echo(search("abc", "aabbcc", 0));
echo(search("abc", "aabbcc", 2));
echo(search([1,2], [[1,2],[2,1]], 0));
echo(search([[1,2]], [[1,2],[2,1]], 0));
echo(search("x", [["x",1],["y",2]], 0, 0));
echo(search(1, [[0,1],[1,0]], 0, 1));
echo(search(["a","b"], "abcab"));
echo(search("ab", "abcab", 0));
echo(search([], []));
echo(search(undef, undef));
echo(search("é", ["é", "e"]));
