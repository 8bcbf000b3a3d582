// search for characters and strings.
echo(search("a", "banana"));
echo(search("a", "banana", 0));
echo(search("an", "banana"));
echo(search("an", "banana", 0));
echo(search("nab", "banana", 1));
echo(search("z", "banana"));
echo(search("", "banana"));
echo(search("a", ""));
echo(search("é", "café"));
echo(search("a", ["a", "b", "a"]));
echo(search("ab", ["ab", "cd", "ab"], 0));
echo(search(["ab"], ["ab", "cd", "ab"], 0));
