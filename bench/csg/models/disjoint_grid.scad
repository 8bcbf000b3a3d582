// A grid of separate drilled blocks: the blocks' bounding boxes are disjoint, so their union
// needs no exact boolean; each block is the same subtree (cached).
module block() difference() { cube(2, center = true); sphere(1.3, $fn = 16); }
for (x = [0:4], y = [0:4]) translate([x * 3, y * 3, 0]) block();
