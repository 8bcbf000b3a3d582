// compare: counts
// 2D hull of circles placed in a loop
linear_extrude(1) hull() { for (a=[0:72:359]) rotate(a) translate([5,0]) circle(1, $fn=8); }
