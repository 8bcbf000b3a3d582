// examples/parametric_lattice.scad prepared for deformation: the same part with its rim's
// inner wall 0.05 mm further in, so that the rim overlaps the layers instead of being flush
// with them. Flush, the rim's wall and the holes' walls are coplanar, and both scadform's and
// openscad's STL exports of the union leave T-junctions there (a hole-wall vertex on a rim
// triangle's edge), which the tetrahedralizer rejects as a self-intersecting surface.
// Every parameter of the lattice still applies (-D radius=50, -D layers=5, -D cell=5, ...).
include <../parametric_lattice.scad>

overlap = 0.05;  // how far the rim reaches into the layers (mm)

linear_extrude((2 * layers - 1) * thickness) difference() {
  circle(r = radius, $fn = rim_fn);
  circle(r = radius - rim - overlap);
}
