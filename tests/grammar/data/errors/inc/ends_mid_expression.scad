echo(1 + 
