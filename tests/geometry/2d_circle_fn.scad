// circle tessellation at several $fn/$fa/$fs, extruded to compare as a solid
linear_extrude(1) circle(r=5);
translate([12,0]) linear_extrude(1) circle(r=5, $fn=7);
translate([24,0]) linear_extrude(1) circle(r=5, $fa=5, $fs=0.3);
translate([36,0]) linear_extrude(1) circle(d=3, $fn=3);
