// angle beyond 360 (and -360) is a full turn without caps
// compare: counts
rotate_extrude(angle=500, $fn=9) translate([2,0]) square(1);
