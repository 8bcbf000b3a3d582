// caps with holes, twisted
// compare: counts
linear_extrude(height=5, twist=-45) difference() { square(10, center=true); circle(3, $fn=12); }
