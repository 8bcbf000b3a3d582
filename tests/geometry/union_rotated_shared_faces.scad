// Cubes sharing whole faces inside a rotated group: the shared faces must still merge when
// the rotation is applied to each cube's vertices
rotate([30, 20, 10]) {
  cube(1);
  translate([1, 0, 0]) cube(1);
  translate([0, 1, 0]) cube([2, 1, 1]);
}
