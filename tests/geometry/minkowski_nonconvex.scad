// non-convex operand: convex decomposition, union of hulls
minkowski() { union() { cube([3, 1, 1]); cube([1, 3, 1]); } sphere(0.3, $fn = 6); }
