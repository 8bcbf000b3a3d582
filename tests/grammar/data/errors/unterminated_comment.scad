echo(1);
 /* abc

