// compare: counts
// a revolved profile with a hole: a hollow ring
rotate_extrude($fn=10) difference() { translate([1,0]) square([4,4]); translate([2.5,2]) circle(1, $fn=8); }
