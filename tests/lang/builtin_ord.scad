echo(ord("A"), ord("a"), ord(" "), ord("é"), ord("€"), ord("😀"));
echo(ord("ab"));
echo(ord(""));
echo(ord(65));
echo(ord(undef));
echo(ord(["a"]));
echo(ord());
echo(ord("a", "b"));
echo([for (c = "hello") ord(c)]);
