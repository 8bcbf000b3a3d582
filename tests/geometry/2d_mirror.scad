// mirrored 2D shapes keep their holes
linear_extrude(1) mirror([1,0]) difference() { square(4); translate([1,1]) square(1); }
translate([2,0]) linear_extrude(1) mirror([0,1]) translate([0,1]) polygon([[0,0],[3,0],[3,3],[0,3],[1,1],[2,1],[2,2],[1,2]],[[0,1,2,3],[4,5,6,7]]);
