// Top-level assignments after instantiations still count for them.
echo(v);
module show() echo("show", v);
show();
v = [1, 2];
v2 = v * 2;
echo(v2);
