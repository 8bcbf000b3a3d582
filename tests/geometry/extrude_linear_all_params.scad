// slices, twist, vector scale and center together
// compare: counts
linear_extrude(height=6, scale=[0.3,2], twist=-33, slices=4, center=true) translate([1,1]) square([3,2]);
