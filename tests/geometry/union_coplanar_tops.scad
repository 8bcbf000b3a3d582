// union coplanar tops
cube([4, 4, 1]); translate([1, 1, 0]) cube([1, 1, 1]); translate([2.5, 2.5, 0]) cube([1, 1, 1]);
