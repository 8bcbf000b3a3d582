// offset of a union of two squares (default r = 1)
// compare: counts
linear_extrude(1) offset(1) union(){ square(3); translate([5,0]) square(3);}
