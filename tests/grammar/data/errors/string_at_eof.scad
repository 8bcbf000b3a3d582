echo(1);
"unfinished