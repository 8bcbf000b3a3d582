// Huge ranges: iterating stops at OpenSCAD's element limit.
r = [0:1e10];
echo(r);
echo([for (i = [0:1e9]) if (i > 2) i][0]);
echo(len([for (i = [0:2000000]) 0]));
