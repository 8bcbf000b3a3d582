echo("crlf line 1");
echo("crlf line 2");
x = 1;
x = 2;
echo(x);
echo(undefined_in_crlf);
