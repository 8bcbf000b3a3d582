// A parenthesised comprehension as a vector element.
echo([(for (i = [0:2]) i)]);
