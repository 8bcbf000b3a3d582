echo(1 );
