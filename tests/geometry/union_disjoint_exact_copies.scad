// Translated copies of one drilled block (evaluated once) side by side at the top level, and
// one copy overlapping another (an exact union of exact solids)
module block() difference() { cube(2, center = true); sphere(1.2, $fn = 12); }
for (x = [0, 3, 6]) translate([x, 0, 0]) block();
translate([7, 1, 0]) block();
