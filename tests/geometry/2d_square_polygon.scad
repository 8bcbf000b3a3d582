// square (centered) and polygon with a hole given by paths
linear_extrude(2) square([4,3], center=true);
translate([10,0]) linear_extrude(1) polygon(points=[[0,0],[10,0],[10,10],[0,10],[2,2],[8,2],[8,8],[2,8]], paths=[[0,1,2,3],[4,5,6,7]]);
