// for and if inside builtin modules.
union() for (i = [0:2]) translate([i, 0, 0]) echo("cube", i);
difference() { if (true) echo("first"); else echo("never"); echo("second"); }
intersection_for (i = [0:1]) rotate(i * 10) echo("rot", i);
