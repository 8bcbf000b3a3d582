// Nearest-handle and inverse-distance (the homework's eq. 2) weights.
#include <limits>

#include "deform/deform.h"
#include "handle_distance.h"

namespace deform {

Eigen::MatrixXd nearestWeights(const Eigen::MatrixXd& V, const Handles& H,
                               const HandleConstraints& hc) {
  const int h = H.count();
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(V.rows(), h);
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    int best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (int j = 0; j < h; ++j) {
      const double d = handleDistance(H, j, V.row(i));
      if (d < bd) {
        bd = d;
        best = j;
      }
    }
    W(i, best) = 1.0;
  }
  for (Eigen::Index k = 0; k < hc.b.size(); ++k) W.row(hc.b(k)) = hc.bc.row(k);
  return W;
}

Eigen::MatrixXd linearWeights(const Eigen::MatrixXd& V, const Handles& H,
                              const HandleConstraints& hc, bool normalize) {
  const int h = H.count();
  Eigen::MatrixXd W(V.rows(), h);
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    int zero = -1;
    for (int j = 0; j < h; ++j) {
      const double d = handleDistance(H, j, V.row(i));
      if (d <= 0.0) zero = j;
      W(i, j) = d > 0.0 ? 1.0 / d : 0.0;
    }
    if (zero >= 0) {  // exactly on a handle that does not constrain it: that handle alone
      W.row(i).setZero();
      W(i, zero) = 1.0;
    }
  }
  for (Eigen::Index k = 0; k < hc.b.size(); ++k) W.row(hc.b(k)) = hc.bc.row(k);
  if (normalize) normalizeRows(W);
  return W;
}

}  // namespace deform
