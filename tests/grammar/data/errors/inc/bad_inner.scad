echo(10);
echo(11 +);
