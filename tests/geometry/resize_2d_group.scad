// 2D resize of a union of children (bbox of all outlines), with a hole, then extruded
linear_extrude(1) resize([4, 4]) difference() {
  union() { square(1); translate([2, 0]) circle(1, $fn = 16); }
  translate([2, 0]) circle(0.3, $fn = 8);
}
