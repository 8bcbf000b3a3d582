// compare: counts
// a negative scalar scale extrudes to a point
linear_extrude(height=5, scale=-0.5) translate([1,0]) square(2);
