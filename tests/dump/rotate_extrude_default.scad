rotate_extrude() translate([2, 0]) circle();
