// Relational operators on strings compare lexicographically.
echo("a" < "b", "b" < "a", "a" < "a");
echo("abc" < "abd", "ab" < "abc", "" < "a");
echo("B" < "a", "Z" > "a");
echo("a" <= "a", "a" >= "b", "b" >= "a");
echo("abc" == "abc", "abc" != "abd", "a" == "A");
echo("é" > "e", "€" > "é");
echo("10" < "9");
