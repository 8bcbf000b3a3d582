// A plate minus many disjoint cylinders (one step) and two overlapping ones
difference() {
  cube([10, 10, 1]);
  for (x = [1:2:9], y = [1:2:9]) translate([x, y, -1]) cylinder(h = 3, r = 0.4, $fn = 8);
  translate([5, 5, 0.5]) rotate([0, 90, 0]) cylinder(h = 12, r = 0.2, center = true, $fn = 6);
  translate([5, 5, 0.5]) rotate([90, 0, 0]) cylinder(h = 12, r = 0.2, center = true, $fn = 6);
}
