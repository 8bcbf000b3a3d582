// Indexing values that are not vectors or strings.
x = 5;
echo(x[0]);
echo(undef[0]);
echo(true[0]);
f = function() 1;
echo(f[0]);
echo((1 / 0)[0]);
echo(undefined_name[0]);
