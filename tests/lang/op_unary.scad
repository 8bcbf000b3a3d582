// Unary minus and plus on every type.
echo(-1, -(-1), -0, +1, +(-1));
echo(-[1, 2, [3]]);
echo(-[]);
echo(-"a");
echo(-true);
echo(-undef);
echo(-[0:3]);
echo(+"a", +[1], +true, +undef);
echo(-(1 / 0), -(0 / 0));
echo(-[1, "a", undef]);
