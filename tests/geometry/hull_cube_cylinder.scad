// hull cube cylinder
hull() { cube(2); translate([4, 0, 0]) cylinder(h = 3, r = 1, $fn = 16); }
