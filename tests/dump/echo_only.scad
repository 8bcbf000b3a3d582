echo("only an echo");
