// compare: counts
// section of a standing torus: two loops, exact (openscad's Nef cut does not use Clipper)
linear_extrude(1) projection(cut=true) rotate([90,0,0]) rotate_extrude($fn=16) translate([4,0]) circle(1, $fn=8);
