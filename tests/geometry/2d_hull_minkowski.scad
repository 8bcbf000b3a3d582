// 2D hull and minkowski
linear_extrude(1) hull() { circle(3, $fn=12); translate([10,4]) square(2); }
translate([0,12]) linear_extrude(1) minkowski() { square([10,5]); circle(1, $fn=8); }
