// A stack of honeycomb discs, each layer's honeycomb turned a little further than the one
// below, held together by a rim. Reverse-engineered from the homework's parametric1..6.stl;
// examples/parametric_lattice.json holds the six parameter sets.

radius = 37.5;  // outer radius of the disc and its rim
layers = 3;     // number of honeycomb layers (the part is 2*layers-1 units tall)
cell = 10;      // circumradius of one honeycomb cell (the spacing of the holes)

// Fixed proportions of the design.
rim = 1;         // width of the rim
wall = 1.25;     // a hole's circumradius is cell - wall
twist = 270;     // total turn of the honeycomb from the bottom layer to the top one
thickness = 1;   // height of a layer and of the gap between two layers
rim_fn = 100;    // facets of the rim's outer circle

// Hole centres of a honeycomb whose lattice starts at (-r, -r): columns 1.5*c apart, every
// other column shifted by half a row.
function honeycomb_centers(r, c) = [
  for (i = [0 : ceil(2 * r / (1.5 * c))], j = [0 : ceil(2 * r / (sqrt(3) * c))])
    [-r + 1.5 * c * i, -r + sqrt(3) * c * (j + (i % 2) / 2)]
];

module honeycomb_holes(r, c) {
  for (p = honeycomb_centers(r, c)) translate(p) circle(r = c - wall, $fn = 6);
}

// One layer: the disc with the holes (turned by `angle`) cut out inside the rim.
module layer(angle) {
  linear_extrude(thickness) difference() {
    circle(r = radius, $fn = rim_fn);
    intersection() {
      circle(r = radius - rim);
      rotate(angle) honeycomb_holes(radius, cell);
    }
  }
}

// Layers k .. layers-1, each one two thicknesses above the previous (recursive).
module stack(k = 0) {
  if (k < layers) {
    translate([0, 0, 2 * thickness * k]) layer(layers > 1 ? k * twist / (layers - 1) : 0);
    stack(k + 1);
  }
}

stack();
// The rim runs the full height and joins the layers.
linear_extrude((2 * layers - 1) * thickness) difference() {
  circle(r = radius, $fn = rim_fn);
  circle(r = radius - rim);
}
