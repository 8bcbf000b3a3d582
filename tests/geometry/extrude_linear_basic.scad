linear_extrude(height=10) square(5);
translate([10,0]) linear_extrude(height=4, center=true, convexity=3) circle(3, $fn=12);
