// Backslash escapes.
echo("tab:\t:end");
echo("newline:\n:end");
echo("cr:\r:end");
echo("backslash:\\:end");
echo("quote:\":end");
echo(len("\t"), len("\n"), len("\r"), len("\\"), len("\""));
echo(str("\\", "\\n"));
echo("\\\"\\");
echo(ord("\t"), ord("\n"), ord("\r"));
echo("a\\tb");
