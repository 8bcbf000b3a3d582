// A closing brace without an opening one.
echo(1);
}
echo(2);
