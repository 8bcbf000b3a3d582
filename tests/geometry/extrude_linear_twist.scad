// twist without slices: helix slice count
linear_extrude(height=10, twist=90) square(5);
translate([15,0]) linear_extrude(height=10, twist=-200) translate([1,0]) square([4,2]);
translate([30,0]) linear_extrude(height=10, twist=360, $fn=10) square(5, center=true);
