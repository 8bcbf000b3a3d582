// scalar, vector and zero scale
linear_extrude(height=10, scale=2) square(5);
translate([20,0]) linear_extrude(height=10, scale=[2,0.5]) square(5);
translate([40,0]) linear_extrude(height=10, scale=0) circle(4, $fn=16);
