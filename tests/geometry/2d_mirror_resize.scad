// mirrored 2D shapes keep their holes; 2D resize with auto
linear_extrude(1) mirror([1,0]) difference() { square(4); translate([1,1]) square(1); }
translate([5,0]) linear_extrude(1) resize([8,0], auto=true) circle(2, $fn=10);
translate([20,0]) linear_extrude(1) resize([3,6]) square([4,2]);
