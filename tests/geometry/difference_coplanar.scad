// the hole shares the top and bottom planes
difference() { cube([3, 3, 3]); translate([1, 1, 0]) cube([1, 1, 3]); }
