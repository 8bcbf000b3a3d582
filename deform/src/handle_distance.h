// Distances to handles (private; shared by handle_constraints.cpp and weights.cpp).
#pragma once

#include "deform/deform.h"

namespace deform {

/// Distance from p to the segment ab.
double pointSegmentDistance(const Eigen::RowVector3d& p, const Eigen::RowVector3d& a,
                            const Eigen::RowVector3d& b);

/// Distance from p to handle j of H (a point, or a bone's segment), in weight-column order.
double handleDistance(const Handles& H, int j, const Eigen::RowVector3d& p);

}  // namespace deform
