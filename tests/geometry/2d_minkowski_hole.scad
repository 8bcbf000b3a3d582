// minkowski of a shape with a hole
// compare: counts
linear_extrude(1) minkowski() { difference() { square(10); translate([3,3]) square(4); } circle(0.5, $fn=6); }
