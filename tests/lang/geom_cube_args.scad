// Builtin module cube with good and bad arguments: only warnings matter here.
cube();
cube(1);
cube([1, 2, 3]);
cube(size = 2, center = true);
cube("a");
cube([1, 2]);
cube([1, "a", 3]);
cube(-1);
cube(size = undef);
cube(1, true, 3);
cube(sz = 3);
cube(center = "yes");
cube([0, 0, 0]);
echo("cube done");
