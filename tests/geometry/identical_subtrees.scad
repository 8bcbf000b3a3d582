// identical subtrees evaluate once (cache)
module post() difference() { cylinder(h = 3, r = 1, $fn = 12); translate([0, 0, -1]) cylinder(h = 5, r = 0.5, $fn = 12); }
for (x = [0, 3, 6]) translate([x, 0, 0]) post();
