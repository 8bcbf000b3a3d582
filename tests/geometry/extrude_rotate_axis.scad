// a profile touching the axis
rotate_extrude($fn=16) square([2,3]);
translate([8,0,0]) rotate_extrude($fn=20) polygon([[0,0],[3,0],[0,4]]);
