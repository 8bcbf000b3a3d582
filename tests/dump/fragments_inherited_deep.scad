$fn = 6;
module outer() { $fa = 5; inner(); }
module inner() { $fs = 0.5; cylinder(); children(); }
outer() sphere();
translate([1, 0, 0]) linear_extrude(1, $fn = 3) circle();
