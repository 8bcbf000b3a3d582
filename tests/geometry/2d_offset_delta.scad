// offset(delta) with and without chamfer
linear_extrude(1) offset(delta=1) polygon([[0,0],[10,0],[0,3]]);
translate([0,10]) linear_extrude(1) offset(delta=1, chamfer=true) polygon([[0,0],[10,0],[0,3]]);
translate([15,0]) linear_extrude(1) offset(delta=-0.5) square([6,4]);
