// Node tree shapes: compared with openscad's .csg export.
cube(2);
translate([1, 2, 3]) sphere(r = 2, $fn = 8);
rotate([0, 90, 0]) cylinder(h = 3, d = 2, center = true);
module part(s) { scale(s) cube(1, center = true); }
color("red") part(2);
difference() { cube(3); for (i = [0:1]) translate([i, 0, 0]) cube(1); }
intersection_for(i = [0:2]) rotate([0, 0, 30 * i]) square(2);
linear_extrude(height = 2, twist = 30) circle(1, $fn = 6);
mirror([0, 1, 0]) polygon([[0, 0], [1, 0], [0, 1]]);
%cube(1);
#sphere(1);
