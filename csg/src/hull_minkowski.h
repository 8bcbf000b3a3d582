// Private: 3D hull/minkowski (hull_minkowski.cpp) and the n-ary union they share with the
// evaluator (evaluate.cpp).
#pragma once

#include <vector>

#include "geometry.h"

namespace csg {

/// Convex hull of all 3D children's vertices; Empty when they span no volume.
Geometry hull3D(Evaluator& ev, const std::vector<Geometry>& children);
/// Minkowski sum of the 3D children, left to right.
Geometry minkowski3D(Evaluator& ev, const std::vector<Geometry>& children);
/// Union of 3D geometries: bbox-disjoint groups are concatenated, overlapping ones go
/// through the backend smallest-first (evaluate.cpp).
Geometry unionAll(Evaluator& ev, const std::vector<Geometry>& parts);

}  // namespace csg
