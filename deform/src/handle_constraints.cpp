// Handles -> constrained vertices (b) and their values (bc).
//
// Default rule: handles must be on the mesh (the TetGen route inserts them as vertices, so the
// distance is ~0); anything farther than snap_relative * (bounding-box diagonal) is an error that
// names the handle. Explicit rule (--handle-tolerance T): the homework's, which constrains the
// vertices within T of a handle and nothing else, and only warns when a handle gets none.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "deform/deform.h"
#include "handle_distance.h"

namespace deform {

double pointSegmentDistance(const Eigen::RowVector3d& p, const Eigen::RowVector3d& a,
                            const Eigen::RowVector3d& b) {
  const Eigen::RowVector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return (p - (a + t * ab)).norm();
}

double handleDistance(const Handles& H, int j, const Eigen::RowVector3d& p) {
  if (j < H.P.size()) return (p - H.C.row(H.P(j))).norm();
  const int b = j - static_cast<int>(H.P.size());
  return pointSegmentDistance(p, H.C.row(H.BE(b, 0)), H.C.row(H.BE(b, 1)));
}

bool handleConstraints(const Eigen::MatrixXd& V, const Handles& H, const HandleRule& rule,
                       HandleConstraints& out, std::string& error) {
  out = HandleConstraints();
  const int h = H.count();
  if (H.CE.rows() > 0) {
    error = "cage edges are not supported (the handles file has " + std::to_string(H.CE.rows()) +
            "); use point or bone handles";
    return false;
  }
  if (h == 0) {
    error = "the handles file has no point or bone handles";
    return false;
  }
  if (V.rows() == 0) {
    error = "the mesh has no vertices";
    return false;
  }
  const double diag = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const bool homework = rule.tolerance >= 0.0;
  const double tol = homework                    ? rule.tolerance
                     : rule.snap_distance >= 0.0 ? rule.snap_distance
                                                 : rule.snap_relative * std::max(diag, 1e-300);
  std::map<int, int> owner;  // vertex -> handle
  auto claim = [&](int v, int j) {
    auto it = owner.find(v);
    if (it != owner.end() && it->second != j) {
      error = H.describe(it->second) + " and " + H.describe(j) + " both constrain mesh vertex " +
              std::to_string(v);
      return false;
    }
    owner[v] = j;
    return true;
  };
  for (int j = 0; j < h; ++j) {
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    int claimed = 0;
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
      const double d = handleDistance(H, j, V.row(i));
      if (d < best) {
        best = d;
        nearest = static_cast<int>(i);
      }
      // points: in the default rule only the nearest vertex (below); bones: all within tol
      if ((homework || j >= H.P.size()) && d <= tol) {
        if (!claim(static_cast<int>(i), j)) return false;
        ++claimed;
      }
    }
    if (!homework && j < H.P.size()) {
      if (best > tol) {
        std::ostringstream m;
        m << H.describe(j) << " is not on the mesh: the nearest vertex (" << nearest << ") is "
          << best << " away (tolerance " << tol
          << "); handles outside the solid, or on a mesh they were not inserted into, need "
             "--handle-tolerance";
        error = m.str();
        return false;
      }
      if (!claim(nearest, j)) return false;
      ++claimed;
    }
    if (!homework && j >= H.P.size()) {
      const int b = j - static_cast<int>(H.P.size());
      for (int e = 0; e < 2; ++e) {
        const Eigen::RowVector3d end = H.C.row(H.BE(b, e));
        const double d = (V.rowwise() - end).rowwise().norm().minCoeff();
        if (d > tol) {
          std::ostringstream m;
          m << H.describe(j) << ": end point (" << end(0) << ", " << end(1) << ", " << end(2)
            << ") is not on the mesh (nearest vertex " << d << " away, tolerance " << tol << ")";
          error = m.str();
          return false;
        }
      }
    }
    if (claimed == 0) {
      std::ostringstream m;
      m << H.describe(j) << " constrains no mesh vertex (nearest is " << best << " away, tolerance "
        << tol << "); its weights are left unconstrained";
      out.warnings.push_back(m.str());
    }
  }
  out.b.resize(owner.size());
  out.bc = Eigen::MatrixXd::Zero(owner.size(), h);
  out.owner.clear();
  int k = 0;
  for (const auto& [v, j] : owner) {
    out.b(k) = v;
    out.bc(k, j) = 1.0;
    out.owner.push_back(j);
    ++k;
  }
  return true;
}

}  // namespace deform
