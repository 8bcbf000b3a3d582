// many spheres
for (i = [0:5]) translate([i * 1.2, 0, 0]) sphere(1, $fn = 10);
