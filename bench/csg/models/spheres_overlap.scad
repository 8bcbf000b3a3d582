// Many overlapping spheres in a ring: one connected cluster, so every union is an exact Nef
// union (union order matters: smallest first).
for (i = [0:11]) rotate(i * 30) translate([4, 0, 0]) sphere(1.6, $fn = 20);
