// Builtin modules instantiate their children: echo order is the tree order.
translate([1, 0, 0]) { echo("t1"); rotate(1) echo("t1r"); }
color("red") scale(2) mirror([0, 1, 0]) echo("nested builtins");
hull() { echo("h1"); union() { echo("h2"); echo("h3"); } }
linear_extrude(1) { echo("e1"); echo("e2"); }
render() intersection_for (i = [0:1]) echo("ifor", i);
