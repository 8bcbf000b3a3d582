// a difference of many circles
// compare: counts
linear_extrude(1) difference() { circle(10); for (i=[0:3]) rotate(i*90) translate([5,0]) circle(2); }
