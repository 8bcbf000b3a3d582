// Private interface of the 2D half of csg/: primitives, triangulation, extrusions, projection
// and surface, on the plain types of geometry.h. The node-level entry points (evaluate2D,
// boolean2D, ...) are in geometry.h; these are the pieces they are made of, exposed for the
// unit tests in tests/csg2d/.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry.h"

namespace csg {

// ----- primitives (primitives2d.cpp) --------------------------------------------------

/// square(size=[x, y], center): empty unless both sides are positive and finite.
Polygon2 makeSquare(double x, double y, bool center);
/// circle(r) with `fragments` vertices at angles 360*i/fragments (degree trig); empty for
/// r <= 0 or infinite r.
Polygon2 makeCircle(double r, int fragments);
/// polygon(points, paths) from its node parameters, unsanitized. Bad points give
/// "ERROR: Unable to convert points[i] = ... to a vec2 of numbers" (and an empty shape),
/// out-of-range indices "WARNING: Point index N is out of bounds (from paths[i][j])".
Polygon2 makePolygon(const scad::Node& node, const Warn& warn);

// ----- small geometry helpers (eval2d.cpp) ----------------------------------------------

struct BBox2 {
  Vec2 min{0, 0}, max{0, 0};
  bool empty = true;
};
BBox2 bbox2(const Polygon2& poly);
/// x' = m00 x + m01 y + m03, y' = m10 x + m11 y + m13; a mirroring matrix keeps each
/// outline's `positive` (orientation is re-derived when it enters Clipper).
Polygon2 transformPolygon(const Polygon2& poly, const Mat4& m);
/// Convex hull of all outline points (counter-clockwise, collinear points dropped).
Polygon2 convexHull(const std::vector<const Polygon2*>& polys);
/// " in file NAME, line N" for a node's location ("" without one).
std::string locationSuffix(const scad::ast::Location& loc);
/// A parameter value printed as openscad's echo prints it (strings quoted).
std::string paramText(const scad::Param& p);

/// resize(newsize, auto) of a 2D shape: x and y scaled to newsize where it is > 0, the others
/// by the largest of those factors where `auto` is set (newsize's z is ignored), as openscad.
/// The 3D evaluator calls it for resize nodes whose children are 2D.
Geometry resize2D(const scad::Node& node, const Geometry& g);

// ----- triangulation (triangulate.cpp, CGAL constrained Delaunay) --------------------

/// Triangulates a sanitized polygon with holes (even-odd nesting) without adding points.
/// `vertices` receives the points of all outlines in order; each triangle is counter-
/// clockwise and indexes `vertices`. Returns false when the triangulation failed.
bool triangulate(const Polygon2& poly, std::vector<Vec2>* vertices,
                 std::vector<std::array<int, 3>>* triangles);

// ----- extrusions (linear_extrude.cpp, rotate_extrude.cpp) -----------------------------

struct LinearExtrudeParams {
  double height = 100;
  bool center = false;
  double twist = 0;
  bool hasTwist = false;
  int slices = 0;  // <= 0: computed from the shape as openscad does
  Vec2 scale{1, 1};
  double fn = 0, fs = 2, fa = 12;
};
/// openscad 2021.01's slice count when `slices` is not given: helix length for a twist,
/// conical spiral for twist with uniform scale, diagonal for non-uniform scale.
int linearExtrudeSlices(const Polygon2& poly, const LinearExtrudeParams& p);
/// The outlines of `poly` that have at least 3 points, in order, each turned so that outer
/// outlines (`positive`) run counter-clockwise and holes clockwise: material on the left of every
/// edge (linear_extrude.cpp; both extrusions start from it).
Polygon2 orientedOutlines(const Polygon2& poly);
/// The extruded solid as polygons (caps triangulated, sides triangles).
PolyMesh linearExtrude(const Polygon2& poly, const LinearExtrudeParams& p);
/// Reverses every face when the signed volume is negative (mirrored profiles).
void orientOutward(PolyMesh* m);

struct RotateExtrudeParams {
  double angle = 360;
  double fn = 0, fs = 2, fa = 12;
};
/// The revolved solid; false with `error` set (openscad's text) when x changes sign.
bool rotateExtrude(const Polygon2& poly, const RotateExtrudeParams& p, PolyMesh* out,
                   std::string* error);

// ----- projection and surface (projection.cpp, surface.cpp) -----------------------------

/// projection(cut=false): union of the faces projected on z=0; cut=true: the section at z=0.
Polygon2 projectMesh(const PolyMesh& mesh, bool cut);

/// surface(file=...) from a .dat height map: rows of numbers, '#' comments. False with a
/// message when the file cannot be read.
bool surfaceFromFile(const std::string& path, bool center, bool invert, PolyMesh* out,
                     std::string* error);

}  // namespace csg
