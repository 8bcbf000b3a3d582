// Plain string literals.
echo("");
echo("a");
echo("hello world");
echo("single ' quote");
echo("with // not a comment");
echo("with /* not a comment */ either");
echo("semicolon; brace { bracket [ paren (");
echo("  leading and trailing  ");
echo("line1
line2");
s = "abc"; echo(s, len(s));
echo("a", "b", "c");
