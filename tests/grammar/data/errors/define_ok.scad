echo(a, b);
