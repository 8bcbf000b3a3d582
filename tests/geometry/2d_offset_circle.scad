// offset(r) of a circle: arc tolerance from the offset radius
// compare: counts
linear_extrude(3) offset(r=1.3) circle(2.7);
