// Private, CGAL-heavy: the Nef solid type shared by nef_backend.cpp and hull_minkowski.cpp only
// (CGAL headers are slow to compile; nothing else includes this).
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>

#include "geometry.h"

namespace csg {

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Nef = CGAL::Nef_polyhedron_3<ExactKernel>;

struct NefSolid : Solid {
  Nef nef;
  explicit NefSolid(Nef n) : nef(std::move(n)) {}
};

inline const Nef& nefOf(const SolidPtr& s) { return static_cast<const NefSolid&>(*s).nef; }

/// Boundary of a Nef polyhedron as an indexed triangle soup (outward orientation).
void nefToTriangles(const Nef& nef, std::vector<Vec3>* vertices,
                    std::vector<std::array<int, 3>>* triangles);

}  // namespace csg
