// compare: counts
// a negative scale component extrudes as 0: towards a line
linear_extrude(height=5, scale=[-1,1]) translate([1,0]) square(2);
