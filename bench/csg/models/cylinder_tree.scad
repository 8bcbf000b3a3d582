// A recursive tree of cylinders: branches overlap at every joint.
module branch(depth, len) {
  cylinder(h = len, r1 = len / 8, r2 = len / 12, $fn = 12);
  if (depth > 0) translate([0, 0, len * 0.9]) {
    rotate([35, 0, 0]) branch(depth - 1, len * 0.7);
    rotate([-35, 0, 120]) branch(depth - 1, len * 0.7);
  }
}
branch(4, 10);
