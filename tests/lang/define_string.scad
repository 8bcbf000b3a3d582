// args: -D s="hello" -D t="with\"quote"
echo(s, len(s));
echo(t);
