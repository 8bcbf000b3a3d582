// 2D booleans through Clipper, then extruded
// compare: counts
linear_extrude(3) difference() {
  union() { square(10); translate([10,5]) circle(4, $fn=20); }
  translate([4,4]) square(2);
  translate([10,5]) circle(1.5, $fn=12);
}
