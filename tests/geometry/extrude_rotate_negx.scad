// a profile on the -x side, and one with a hole
rotate_extrude($fn=8) translate([-11,0]) square(1);
translate([0,0,5]) rotate_extrude($fn=12, angle=200) translate([2,-2]) difference() { square(4); translate([1,1]) square(2); }
