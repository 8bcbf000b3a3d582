// Linear blend skinning: V'_i = sum_j W_ij T_j [V_i; 1], T_j affine 3 by 4.
//
// Precompute once per (V, W): the LBS matrix A (#V by 4h, A(i, 4j+k) = W_ij * [V_i 1]_k). Each
// pose is then a single dense product V' = A * P with P (4h by 3) the stacked T_j transposed,
// the split that keeps interactive posing at one product per frame.
#include "deform/deform.h"

namespace deform {

Eigen::MatrixXd lbsMatrix(const Eigen::MatrixXd& V, const Eigen::MatrixXd& W) {
  const Eigen::Index n = V.rows(), h = W.cols();
  Eigen::MatrixXd A(n, 4 * h);
  for (Eigen::Index j = 0; j < h; ++j) {
    A.col(4 * j + 0) = W.col(j).cwiseProduct(V.col(0));
    A.col(4 * j + 1) = W.col(j).cwiseProduct(V.col(1));
    A.col(4 * j + 2) = W.col(j).cwiseProduct(V.col(2));
    A.col(4 * j + 3) = W.col(j);
  }
  return A;
}

Eigen::MatrixXd weightsFromLbs(const Eigen::MatrixXd& A) {
  const Eigen::Index h = A.cols() / 4;
  Eigen::MatrixXd W(A.rows(), h);
  for (Eigen::Index j = 0; j < h; ++j) W.col(j) = A.col(4 * j + 3);
  return W;
}

Pose identityPose(int h) {
  Pose P = Pose::Zero(4 * h, 3);
  for (int j = 0; j < h; ++j) P.block<3, 3>(4 * j, 0).setIdentity();
  return P;
}

Eigen::MatrixXd applyPose(const Eigen::MatrixXd& A, const Pose& pose) { return A * pose; }

}  // namespace deform
