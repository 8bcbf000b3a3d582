$fn = 8;
sphere();
module m() sphere();
m($fn = 20);
translate([1, 0, 0]) { $fa = 3; sphere(); }
