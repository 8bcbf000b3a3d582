// Lumped barycentric mass matrix and the bilaplacian Q = L M^-1 L.
//
// M_ii = sum over the elements T containing vertex i of |T| / 4 (tets) or |T| / 3 (triangles),
// |T| the unsigned volume (area), so trace(M) is the mesh volume (area). Q is the discrete
// biharmonic energy's Hessian of bounded biharmonic weights (Jacobson et al. 2011).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "deform/deform.h"

namespace deform {

Eigen::SparseMatrix<double> massMatrix(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Ele) {
  const Eigen::Index n = V.rows();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n);
  if (Ele.cols() == 4) {
    for (Eigen::Index t = 0; t < Ele.rows(); ++t) {
      const Eigen::Vector3d p0 = V.row(Ele(t, 0)).transpose();
      const Eigen::Vector3d e1 = V.row(Ele(t, 1)).transpose() - p0;
      const Eigen::Vector3d e2 = V.row(Ele(t, 2)).transpose() - p0;
      const Eigen::Vector3d e3 = V.row(Ele(t, 3)).transpose() - p0;
      const double vol = std::abs(e1.dot(e2.cross(e3))) / 6.0;
      for (int c = 0; c < 4; ++c) m(Ele(t, c)) += vol / 4.0;
    }
  } else if (Ele.cols() == 3) {
    for (Eigen::Index f = 0; f < Ele.rows(); ++f) {
      const Eigen::Vector3d p0 = V.row(Ele(f, 0)).transpose();
      const Eigen::Vector3d e1 = V.row(Ele(f, 1)).transpose() - p0;
      const Eigen::Vector3d e2 = V.row(Ele(f, 2)).transpose() - p0;
      const double area = 0.5 * e1.cross(e2).norm();
      for (int c = 0; c < 3; ++c) m(Ele(f, c)) += area / 3.0;
    }
  } else {
    return Eigen::SparseMatrix<double>();
  }
  Eigen::SparseMatrix<double> M(n, n);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(n);
  for (Eigen::Index i = 0; i < n; ++i) trip.emplace_back(i, i, m(i));
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

Eigen::SparseMatrix<double> bilaplacian(const Eigen::SparseMatrix<double>& L,
                                        const Eigen::SparseMatrix<double>& M) {
  using SpMat = Eigen::SparseMatrix<double>;
  const Eigen::Index n = L.rows();
  Eigen::VectorXd inv(M.rows());
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const double m = M.coeff(i, i);
    inv(i) = m > 0.0 ? 1.0 / m : 0.0;  // isolated vertices: no energy
  }
  SpMat Lc = L;  // compressed, sorted columns (L is symmetric: column k is row k)
  Lc.makeCompressed();
  const int* outer = Lc.outerIndexPtr();
  const int* inner = Lc.innerIndexPtr();
  const double* val = Lc.valuePtr();
  // Column j of Q: sum over k in column j of (L_ik * L_kj) * inv_k, accumulated densely. The
  // terms of Q_ij and Q_ji are the same products, added in the same (increasing k) order, so Q
  // comes out exactly symmetric.
  std::vector<int> mark(n, -1), outerQ(n + 1, 0), innerQ;
  std::vector<double> acc(n, 0.0), valQ;
  innerQ.reserve(4 * static_cast<std::size_t>(Lc.nonZeros()));
  valQ.reserve(innerQ.capacity());
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::size_t start = innerQ.size();
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int k = inner[p];
      const double lkj = val[p], dk = inv(k);
      for (int q = outer[k]; q < outer[k + 1]; ++q) {
        const int i = inner[q];
        if (mark[i] != j) {
          mark[i] = static_cast<int>(j);
          innerQ.push_back(i);
          acc[i] = 0.0;
        }
        acc[i] += (val[q] * lkj) * dk;
      }
    }
    std::sort(innerQ.begin() + start, innerQ.end());
    for (std::size_t a = start; a < innerQ.size(); ++a) valQ.push_back(acc[innerQ[a]]);
    outerQ[j + 1] = static_cast<int>(innerQ.size());
  }
  const SpMat Q = Eigen::Map<const SpMat>(n, n, static_cast<Eigen::Index>(innerQ.size()),
                                          outerQ.data(), innerQ.data(), valQ.data());
  return Q.pruned();
}

}  // namespace deform
