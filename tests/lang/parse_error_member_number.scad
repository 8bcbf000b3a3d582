// Member access needs a name.
v = [1, 2];
echo(v.0);
