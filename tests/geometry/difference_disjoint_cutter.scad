// a cutter outside the bounding box is skipped
// compare: counts
difference() { cube(2); translate([5, 5, 5]) sphere(1); }
