// Private: 3D primitives (tessellate.cpp) and mesh helpers shared inside csg/.
#pragma once

#include <map>
#include <string>

#include "csg/csg.h"
#include "geometry.h"

namespace csg {

/// Primitives whose vertex count would exceed this are refused with an ERROR (exit 1):
/// together with kMaxFragments this is the huge-$fn policy.
constexpr long kMaxPrimitiveVertices = 4000000;

/// Each returns false for an empty primitive (non-positive sizes, as openscad); `failed` is
/// set when the primitive was refused (too many vertices) and an ERROR was emitted.
bool makeCube(const scad::Node& node, PolyMesh* out);
bool makeSphere(const scad::Node& node, const Warn& warn, PolyMesh* out, bool* failed);
bool makeCylinder(const scad::Node& node, const Warn& warn, PolyMesh* out, bool* failed);
bool makePolyhedron(const scad::Node& node, const Warn& warn, PolyMesh* out);

/// " in file NAME, line N" for a node with a location, as openscad suffixes warnings.
std::string locationSuffix(const scad::Node& node);

/// fragmentsFromR for a node's $fn/$fa/$fs, warning when the count hits kMaxFragments.
int cappedFragments(const scad::Node& node, double r, const Warn& warn);

double determinant3(const Mat4& m);

/// The Newell normal of a polygon (not normalized; twice its area in length for a planar one).
Vec3 newellNormal(const std::vector<Vec3>& poly);
/// Triangulates one planar polygon (indices into `poly`), keeping its orientation.
void triangulatePolygon(const std::vector<Vec3>& poly, std::vector<std::array<int, 3>>* tris);
/// Triangulates every face and merges identical vertices.
void polyMeshToMesh(const PolyMesh& pm, Mesh* out);
BBox3 bboxOf(const PolyMesh& pm);

}  // namespace csg
