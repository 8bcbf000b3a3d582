// A keyword as an argument name.
echo(echo = "named echo");
