rotate_extrude() translate([3,0]) circle(1, $fn=10);
translate([0,0,5]) rotate_extrude($fs=1, $fa=5) translate([10,0]) square(1);
