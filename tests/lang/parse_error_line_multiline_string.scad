// The error line counts the newlines inside a string literal.
s = "line 2
line 3
line 4";
echo(s);
x = ;
