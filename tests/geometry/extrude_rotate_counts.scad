// compare: counts
rotate_extrude(angle=135, $fa=6, $fs=0.5) translate([4,1]) circle(1.5);
