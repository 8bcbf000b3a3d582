// Rotated cubes whose bounding boxes overlap but which a plane separates (concatenated
// without a boolean), plus one that overlaps the first (an exact union)
rotate([0, 0, 45]) cube([4, 1, 1], center = true);
translate([0, 1.6, 0]) rotate([0, 0, 45]) cube([4, 1, 1], center = true);
translate([1, 0, 0.5]) rotate([20, 0, 0]) cube([0.5, 3, 0.5], center = true);
