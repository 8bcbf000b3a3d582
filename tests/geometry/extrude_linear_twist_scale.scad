// twist with uniform scale (conical spiral) and with non-uniform scale
linear_extrude(height=10, twist=90, scale=0.5) square(5);
translate([15,0]) linear_extrude(height=10, twist=360, scale=3) square(5);
translate([40,0]) linear_extrude(height=10, twist=90, scale=[2,1]) square(5);
