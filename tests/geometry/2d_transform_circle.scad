// a non-uniformly scaled, rotated circle
// compare: counts
linear_extrude(2) scale([2,0.5]) rotate(30) circle(3, $fn=9);
