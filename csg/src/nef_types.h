// Private, CGAL-heavy: the Nef solid type shared by nef_backend.cpp and hull_minkowski.cpp only
// (CGAL headers are slow to compile; nothing else includes this).
#pragma once

#include <CGAL/Cartesian.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Nef_polyhedron_3.h>

#include "geometry.h"

namespace csg {

// OpenSCAD 2021.01's kernel (Cartesian over GMP rationals) by default; Epeck (lazy exact)
// with -DSCADFORM_NEF_EPECK. Measured in bench/csg/RESULTS.md: Epeck's lazy constructions
// make nested transformed unions (cylinder_tree) about twice as slow.
#ifdef SCADFORM_NEF_EPECK
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
#else
using ExactKernel = CGAL::Cartesian<CGAL::Gmpq>;
#endif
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
