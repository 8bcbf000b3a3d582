// two cubes meeting along one edge (not 2-manifold, in both programs)
cube(1); translate([1, 1, 0]) cube(1);
