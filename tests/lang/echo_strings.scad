// Strings in echo are quoted and escape quotes and backslashes.
echo("plain");
echo("with \"quotes\"");
echo("back\\slash");
echo("tab\tand\nnewline");
echo(["a", "\"", "\\"]);
echo("");
echo("é€😀");
echo(str("x"), str("\""));
echo(s = "named");
