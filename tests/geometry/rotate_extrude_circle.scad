// rotate extrude circle
rotate_extrude($fn = 16) translate([3, 0]) circle(1, $fn = 10);
