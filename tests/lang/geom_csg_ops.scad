// Boolean and hull modules with children.
union() { echo("u1"); echo("u2"); }
difference() { echo("d1"); echo("d2"); }
intersection() { echo("i1"); echo("i2"); }
hull() echo("hull");
minkowski() { echo("m1"); echo("m2"); }
render() echo("render");
render(convexity = 2) echo("render convexity");
group() echo("group");
union();
difference();
echo("csg done");
