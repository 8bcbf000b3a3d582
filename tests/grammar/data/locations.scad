echo(u1);
echo(u2, u3,
  u4);
/* a comment
   over lines */ echo(u5);
echo("a string
over lines", u6);
// include <nothing.scad>
echo([u7,
[u8]], "\n", u9);
include <loc/inner.scad>
echo(u10); echo(
u11);
include <loc/deeper/deepest.scad>
echo(u12);
echo(u13);echo(u14); /*  */ echo(u15); echo("", u16);
	echo(u17);
