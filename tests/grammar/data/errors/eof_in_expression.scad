echo(1 +


