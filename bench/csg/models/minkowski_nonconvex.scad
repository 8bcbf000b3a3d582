// Non-convex minkowski: a cross-shaped plate with a hole, rounded by a small sphere.
minkowski() {
  difference() {
    union() {
      cube([9, 3, 1], center = true);
      cube([3, 9, 1], center = true);
    }
    cylinder(h = 3, r = 0.8, center = true, $fn = 10);
  }
  sphere(0.4, $fn = 8);
}
