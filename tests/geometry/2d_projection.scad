// projection of a 3D shape, extruded back
linear_extrude(1) projection() rotate([30,20,0]) cube([4,3,2]);
translate([10,0,0]) linear_extrude(1) projection() sphere(3, $fn=12);
