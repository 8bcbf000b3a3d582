// offset(r): outward and inward, default and explicit fragments
linear_extrude(1) offset(r=2) square(10);
translate([20,0]) linear_extrude(1) offset(r=1.5, $fn=16) polygon([[0,0],[10,0],[5,3],[0,8]]);
translate([40,0]) linear_extrude(1) offset(r=-1) difference() { square(10); translate([3,3]) square(4); }
