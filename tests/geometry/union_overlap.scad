// union overlap
union() { cube(2); translate([1, 1, 1]) cube(2); }
