// n-ary 2D intersection
// compare: counts
linear_extrude(2) intersection() {
  square(10);
  translate([10,5]) circle(6, $fn=24);
  translate([3,-2]) rotate(20) square(10);
}
