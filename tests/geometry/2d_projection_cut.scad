// section by z=0
linear_extrude(1) projection(cut=true) rotate([30,20,0]) cube([4,3,2], center=true);
translate([10,0,0]) linear_extrude(1) projection(cut=true) translate([0,0,-1]) cube(2);
