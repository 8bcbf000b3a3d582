echo(a);
