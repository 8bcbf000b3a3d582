// Two assignments with no semicolon between them.
a = 1
b = 2;
echo(a, b);
