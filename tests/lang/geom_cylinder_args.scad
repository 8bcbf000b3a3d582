// cylinder arguments.
cylinder();
cylinder(h = 2, r = 1);
cylinder(h = 2, r1 = 1, r2 = 0);
cylinder(h = 2, d = 2);
cylinder(h = 2, d1 = 2, d2 = 1);
cylinder(h = -1, r = 1);
cylinder(h = "a", r = 1);
cylinder(h = 1, r = "b");
cylinder(2, 1, 0.5, true);
cylinder(h = 1, r = 1, center = true, $fn = 6);
cylinder(h = 1, r = 1, r1 = 2);
cylinder(hh = 1);
echo("cylinder done");
