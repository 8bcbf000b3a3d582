// args: -D unused=7
echo("defines that nothing reads");
