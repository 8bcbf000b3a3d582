hull() { square(); translate([2, 0]) circle(0.5, $fn = 8); }
minkowski() { square(2); circle(0.25); }
