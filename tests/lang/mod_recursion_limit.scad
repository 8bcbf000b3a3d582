// OpenSCAD 2021.01 stops module recursion a little below 3,470 levels (this form).
module deep(n) { if (n > 0) deep(n - 1); else echo("bottom", n); }
deep(3400);
echo("3400 levels done");
deep(3500);
echo("not reached");
