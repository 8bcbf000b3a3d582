// hull of a polygon and a default circle
// compare: counts
linear_extrude(1) hull() { polygon([[0,0],[5,1],[2,2]]); translate([8,8]) circle(1); }
