// $fn, $fa and $fs passed to builtin modules with odd values.
sphere(1, $fn = -1);
sphere(1, $fn = "a");
sphere(1, $fa = 0);
sphere(1, $fs = 0);
circle(1, $fn = 1e9);
cylinder(h = 1, r = 1, $fn = 0.5);
echo("special vars done", $fn, $fa, $fs);
