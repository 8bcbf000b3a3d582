// a rotate_extrude groove cut from a linear_extrude (3D boolean of two extrusions)
difference() { linear_extrude(5) circle(5); rotate_extrude($fn=20) translate([5,2.5]) circle(1.5, $fn=10); }
