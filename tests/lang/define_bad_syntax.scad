// args: -D x=1+
echo("file body");
