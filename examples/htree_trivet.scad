// H-tree trivet: a flat hot pad whose ribs form an H-tree fractal inside a square frame,
// standing on four round corner feet. Print it upside down (the ribs' top face on the bed, feet
// up): the feet then only overhang the open corner cells by a few mm, which bridges without
// supports. PLA is fine for pots up to ~60 C; use PETG or ASA for hot pans. Three parameter
// sets are in examples/htree_trivet.json.

size = 120;       // outer side of the square frame (mm)
depth = 4;        // recursion depth of the H-tree (each level halves the H)
rib = 4;          // width of frame and ribs (mm)
height = 6;       // height of frame and ribs (mm)
foot_d = 14;      // diameter of the four corner feet (mm)
foot_h = 2;       // how far a foot stands below the ribs (mm)
$fn = 48;

// The H-tree outline in 2D: a horizontal bar of length l (centered), a vertical bar of length
// l at each end, then an H of half the size, turned a quarter, at each of the four tips
// (recursive). Built in 2D and extruded once, which is much faster than unioning solids.
module htree(l, level) {
  if (level > 0) {
    square([l, rib], center = true);
    for (sx = [-1, 1]) {
      translate([sx * l / 2, 0]) square([rib, l], center = true);
      for (sy = [-1, 1]) translate([sx * l / 2, sy * l / 2]) rotate(90) htree(l / 2, level - 1);
    }
  }
}

module frame() {
  difference() {
    square(size, center = true);
    square(size - 2 * rib, center = true);
  }
}

union() {
  // The H-tree spans less than size/2 from the centre (l/2 + l/4 + ... < l), so it stays
  // inside the frame.
  linear_extrude(height) {
    frame();
    htree(size / 2, depth);
  }
  for (sx = [-1, 1], sy = [-1, 1])
    translate([sx * (size - foot_d) / 2, sy * (size - foot_d) / 2, -foot_h])
      cylinder(d = foot_d, h = foot_h + height / 2);
}
