// Carriage returns inside a string literal, and a CR-LF file.
echo("ab");
echo(len("ab"), len("c
d"));
echo(undefined_here);
