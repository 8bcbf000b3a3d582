// projection of a tilted cylinder, extruded back
// compare: counts
linear_extrude(5) projection() rotate([45,0,0]) cylinder(r=2, h=6, $fn=10);
