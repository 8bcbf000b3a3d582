// Indexing and measuring a range.
r = [0:2:10];
echo(r[0], r[1], r[2], r[3]);
echo(len(r));
echo(r.x);
echo(concat(r, [99]));
echo([for (x = r) x]);
echo([each r]);
echo(max(r), min([for (x = r) x]));
