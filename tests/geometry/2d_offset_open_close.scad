// offset(r=-2) then offset(r=2): rounds the inside corners only
// compare: counts
linear_extrude(1) offset(r=2) offset(r=-2) square(10);
