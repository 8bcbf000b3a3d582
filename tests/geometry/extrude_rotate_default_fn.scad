// fragments from the largest x with the default $fa/$fs
// compare: counts
rotate_extrude() translate([2.5,0.3]) circle(1.2);
