// DEPRECATED messages of 2021.01.
assign(x = 1, y = 2) echo(x, y);
module m() child(0);
m() echo("via child()");
module n() child();
n() echo("child() without index");
import_stl("nothing.stl");
echo("after");
