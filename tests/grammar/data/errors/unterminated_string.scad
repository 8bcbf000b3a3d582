echo(1);

 a = "abc

