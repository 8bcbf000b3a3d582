// The lattice of examples/parametric_lattice.scad (set parametric1, its defaults) prepared for
// deformation: the rim's inner wall sits 0.05 mm inside the layers instead of flush with them.
// Flush, the rim's wall and the holes' walls are coplanar, and both scadform's and openscad's
// STL exports of the union leave T-junctions there (a hole-wall vertex on a rim triangle's
// edge), which the tetrahedralizer rejects as a self-intersecting surface.
use <../parametric_lattice.scad>

overlap = 0.05;  // how far the rim reaches into the layers (mm)
radius = 37.5;   // as parametric_lattice.scad's defaults
layers = 3;
rim = 1;
thickness = 1;

stack();
linear_extrude((2 * layers - 1) * thickness) difference() {
  circle(r = radius, $fn = 100);
  circle(r = radius - rim - overlap);
}
