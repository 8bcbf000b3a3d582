// An escaped quote that leaves the string open.
echo("abc\");
echo("next");
