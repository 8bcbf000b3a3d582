cylinder(h = 1, r = 1, $fn = 6);
cylinder(h = 1, r = 1, $fa = 1, $fs = 0.1);
$fs = 0.5;
cylinder();
