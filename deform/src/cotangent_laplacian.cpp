// Cotangent Laplacian of a tet or triangle mesh.
//
// Notation
//   V        #V by 3 vertex positions; Ele  #Ele by 4 (tets) or by 3 (triangles) vertex indices
//   L        #V by #V, symmetric; L_ij off the diagonal, L_ii = -sum_{j != i} L_ij
//   d_ab     squared length of the element edge between local corners a and b
//   G        3 by 3 Gram matrix of a tet's edge vectors e_a = p_a - p_0 (a = 1..3):
//            G_ab = e_a . e_b = (d_0a + d_0b - d_ab) / 2, so it needs edge lengths only
//   vol      tet volume = sqrt(det G) / 6
//   phi_a    the linear hat function of corner a on the tet
//
// Sign convention: libigl's. L is negative semidefinite; for well-shaped elements L_ij >= 0 off
// the diagonal and L_ii <= 0. L * (constant) = 0 by construction.
//
// Tets. The brief's formula L_ij = sum_T (1/6) l_kl cot(theta_kl) (kl the edge opposite ij in T,
// theta_kl the dihedral angle at kl) equals -vol * grad(phi_i) . grad(phi_j) (the finite-element
// stiffness with the sign flipped): grad(phi_i) = -A_i n_i / (3 vol) with A_i, n_i the area and
// outward normal of the face opposite i, n_i . n_j = -cos(theta_kl) and
// sin(theta_kl) = 3 vol l_kl / (2 A_i A_j). The gradients of phi_1..phi_3 are the rows of E^-T
// (E = [e_1 e_2 e_3]), so grad(phi_a) . grad(phi_b) = (G^-1)_ab, and
//     vol * (G^-1)_ab = adj(G)_ab / (6 sqrt(det G)),
// a polynomial in the squared edge lengths over one square root: no angle, no normal, no
// division by a face area, so slivers do not produce inf/nan (a tet with det G <= 0 contributes
// nothing). Corner 0's entries follow from the rows of the local matrix summing to zero.
//
// Triangles. L_ij = (cot alpha + cot beta) / 2 over the two triangles sharing ij, with
// cot at the corner opposite edge c: (a^2 + b^2 - c^2) / (4 area), area from Heron's formula in
// its stable form (sorted lengths).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "deform/deform.h"

namespace deform {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

double sqDist(const Eigen::MatrixXd& V, int a, int b) {
  return (V.row(a) - V.row(b)).squaredNorm();
}

// Local 4 by 4 Laplacian of one tet from its squared edge lengths: K_ab = -vol
// grad(phi_a).grad(phi_b).
void tetEntries(const std::array<double, 6>& d01_02_03_12_13_23, double K[4][4]) {
  const double d01 = d01_02_03_12_13_23[0], d02 = d01_02_03_12_13_23[1],
               d03 = d01_02_03_12_13_23[2], d12 = d01_02_03_12_13_23[3],
               d13 = d01_02_03_12_13_23[4], d23 = d01_02_03_12_13_23[5];
  const double g11 = d01, g22 = d02, g33 = d03;
  const double g12 = 0.5 * (d01 + d02 - d12);
  const double g13 = 0.5 * (d01 + d03 - d13);
  const double g23 = 0.5 * (d02 + d03 - d23);
  // adjugate of the symmetric G
  const double a11 = g22 * g33 - g23 * g23;
  const double a22 = g11 * g33 - g13 * g13;
  const double a33 = g11 * g22 - g12 * g12;
  const double a12 = g13 * g23 - g12 * g33;
  const double a13 = g12 * g23 - g13 * g22;
  const double a23 = g12 * g13 - g11 * g23;
  const double det = g11 * a11 + g12 * a12 + g13 * a13;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) K[a][b] = 0.0;
  if (!(det > 0.0)) return;
  const double s = -1.0 / (6.0 * std::sqrt(det));
  // S_ab = vol * grad phi_a . grad phi_b for a, b in 1..3
  const double S[3][3] = {{a11, a12, a13}, {a12, a22, a23}, {a13, a23, a33}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) K[a + 1][b + 1] = s * S[a][b];
  for (int a = 1; a < 4; ++a) {
    double row = 0.0;
    for (int b = 1; b < 4; ++b) row += K[a][b];
    K[0][a] = K[a][0] = -row;  // rows of the local stiffness sum to zero
  }
  K[0][0] = -(K[0][1] + K[0][2] + K[0][3]);
}

// cot of the angle opposite the edge of squared length c2, given the other two squared lengths.
double cotOpposite(double a2, double b2, double c2, double area) {
  return (a2 + b2 - c2) / (4.0 * area);
}

double heronArea(double a, double b, double c) {
  // Kahan's stable form: a >= b >= c
  if (a < b) std::swap(a, b);
  if (a < c) std::swap(a, c);
  if (b < c) std::swap(b, c);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
}

}  // namespace

Eigen::SparseMatrix<double> cotangentLaplacian(const Eigen::MatrixXd& V,
                                               const Eigen::MatrixXi& Ele) {
  const int n = static_cast<int>(V.rows());
  Eigen::SparseMatrix<double> L(n, n);
  Triplets trip;
  if (Ele.cols() == 4) {
    // off-diagonal entries per tet, the diagonal summed densely (L_ii = -sum_j L_ij)
    std::vector<double> diag(n, 0.0);
    trip.reserve(Ele.rows() * 12 + n);
    for (Eigen::Index t = 0; t < Ele.rows(); ++t) {
      const int v[4] = {Ele(t, 0), Ele(t, 1), Ele(t, 2), Ele(t, 3)};
      const std::array<double, 6> d = {sqDist(V, v[0], v[1]), sqDist(V, v[0], v[2]),
                                       sqDist(V, v[0], v[3]), sqDist(V, v[1], v[2]),
                                       sqDist(V, v[1], v[3]), sqDist(V, v[2], v[3])};
      double K[4][4];
      tetEntries(d, K);
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          if (a != b) {
            trip.emplace_back(v[a], v[b], K[a][b]);
            diag[v[a]] -= K[a][b];
          }
    }
    for (int i = 0; i < n; ++i) trip.emplace_back(i, i, diag[i]);
  } else if (Ele.cols() == 3) {
    trip.reserve(Ele.rows() * 12);
    for (Eigen::Index f = 0; f < Ele.rows(); ++f) {
      const int v[3] = {Ele(f, 0), Ele(f, 1), Ele(f, 2)};
      // squared length of the edge opposite corner c
      const double d[3] = {sqDist(V, v[1], v[2]), sqDist(V, v[2], v[0]), sqDist(V, v[0], v[1])};
      const double area = heronArea(std::sqrt(d[0]), std::sqrt(d[1]), std::sqrt(d[2]));
      if (!(area > 0.0)) continue;
      for (int c = 0; c < 3; ++c) {
        const int i = v[(c + 1) % 3], j = v[(c + 2) % 3];
        const double w = 0.5 * cotOpposite(d[(c + 1) % 3], d[(c + 2) % 3], d[c], area);
        trip.emplace_back(i, j, w);
        trip.emplace_back(j, i, w);
        trip.emplace_back(i, i, -w);
        trip.emplace_back(j, j, -w);
      }
    }
  } else {
    return Eigen::SparseMatrix<double>();
  }
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

}  // namespace deform
