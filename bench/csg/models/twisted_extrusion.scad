// A twisted extrusion of a holed 2D shape, cut by cylinders.
difference() {
  linear_extrude(height = 10, twist = 120, slices = 30)
    difference() { square(6, center = true); circle(1.5, $fn = 24); }
  for (z = [2, 5, 8]) translate([0, 0, z]) rotate([90, 0, 0]) cylinder(h = 10, r = 0.8, center = true, $fn = 12);
}
