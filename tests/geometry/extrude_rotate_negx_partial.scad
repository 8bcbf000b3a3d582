// compare: counts
// a partial negative turn of a -x profile with a hole
rotate_extrude(angle=-120, $fn=9) translate([-5,0]) difference() { square(3); translate([1,1]) square(1); }
