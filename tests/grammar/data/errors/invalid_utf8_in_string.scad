echo("ÿþ");
echo(2);
