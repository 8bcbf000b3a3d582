// A vector that is never closed.
v = [1, 2, 3;
echo(v);
