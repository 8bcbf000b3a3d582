rotate_extrude($fn = 32) translate([2, 0]) circle();
rotate_extrude(angle = 180, $fa = 3, $fs = 0.25) translate([2, 0]) circle();
