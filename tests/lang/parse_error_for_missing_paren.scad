// for without its closing parenthesis.
for (i = [0:3] echo(i);
