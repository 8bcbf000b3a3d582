// union group module
module m() { cube(1); translate([0.5, 0, 0]) cube(1); }
m();
