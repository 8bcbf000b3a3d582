linear_extrude(height=10, twist=90, slices=5) square(5);
translate([15,0]) linear_extrude(height=6, twist=30, slices=1) square(5);
