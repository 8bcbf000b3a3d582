// Strings have no arithmetic; concatenation goes through str().
echo("a" + "b");
echo("ab" * 2);
echo(-"a");
echo("5" + 5);
echo(str("a", "b"), str("a", 1, [2]));
echo("abc" == "abc");
echo("abc"[0] == "a");
