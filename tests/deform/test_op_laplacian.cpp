// Cotangent Laplacian and mass matrix: hand-computed tetrahedron, analytic properties on a
// TetGen mesh of a cube, triangle meshes.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>
#include <set>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

// The unit cube [0,1]^3 as a closed, outward-oriented triangle surface.
TriSurface unitCube() {
  TriSurface S;
  S.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) S.V.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  S.F.resize(12, 3);
  S.F << 0, 2, 1, 1, 2, 3,  // z = 0
      4, 5, 6, 5, 7, 6,     // z = 1
      0, 1, 4, 1, 5, 4,     // y = 0
      2, 6, 3, 3, 6, 7,     // y = 1
      0, 4, 2, 2, 4, 6,     // x = 0
      1, 3, 5, 3, 7, 5;     // x = 1
  return S;
}

// (no Y: with Y TetGen may not split the surface and then cannot refine the cube at all)
TetMesh cubeTets(const std::string& switches = "pq1.414a0.005") {
  TetMesh M;
  HandleVertices hv;
  int nSurf = 0;
  std::vector<std::string> notes;
  std::string err;
  TetgenOptions opt;
  opt.switches = switches;
  EXPECT_TRUE(tetrahedralizeSurface(unitCube(), HandleGeometry(), opt, M, hv, nSurf, notes, err))
      << err;
  return M;
}

// Interior dihedral angle at edge (k,l) between the faces (k,l,i) and (k,l,j), from coordinates.
double dihedral(const Eigen::Vector3d& pk, const Eigen::Vector3d& pl, const Eigen::Vector3d& pi,
                const Eigen::Vector3d& pj) {
  const Eigen::Vector3d e = (pl - pk).normalized();
  Eigen::Vector3d u = pi - pk, v = pj - pk;
  u -= u.dot(e) * e;
  v -= v.dot(e) * e;
  return std::acos(u.normalized().dot(v.normalized()));
}

std::set<int> boundaryVertices(const TetMesh& M) {
  Eigen::MatrixXi F = boundaryFaces(M.T);
  std::set<int> b;
  for (int f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) b.insert(F(f, c));
  return b;
}

}  // namespace

TEST(CotangentLaplacian, HandComputedCornerTet) {
  // Corner tet of the unit cube. Edge 1-2 is opposite edge 0-3 (the z axis), whose dihedral
  // angle between the planes x=0 and y=0 is 90 degrees: L_12 = 0. Edge 0-1 is opposite edge
  // 2-3 (length sqrt 2) between the plane x=0 and the plane x+y+z=1: cos = 1/sqrt3, cot = 1/sqrt2,
  // L_01 = sqrt2 * (1/sqrt2) / 6 = 1/6. Likewise L_02 = L_03 = 1/6 and L_12 = L_13 = L_23 = 0.
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Eigen::MatrixXi T(1, 4);
  T << 0, 1, 2, 3;
  Eigen::MatrixXd L = Eigen::MatrixXd(cotangentLaplacian(V, T));
  Eigen::MatrixXd expect(4, 4);
  const double s = 1.0 / 6.0;
  expect << -3 * s, s, s, s, s, -s, 0, 0, s, 0, -s, 0, s, 0, 0, -s;
  EXPECT_LT((L - expect).cwiseAbs().maxCoeff(), 1e-15) << L;
}

TEST(CotangentLaplacian, MatchesDihedralAngleFormulaOnRandomTets) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int pairs[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                           {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};  // i j | k l
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd V(4, 3);
    for (int i = 0; i < 4; ++i) V.row(i) << u(rng), u(rng), u(rng);
    Eigen::MatrixXi T(1, 4);
    T << 0, 1, 2, 3;
    Eigen::MatrixXd L = Eigen::MatrixXd(cotangentLaplacian(V, T));
    for (const auto& p : pairs) {
      const Eigen::Vector3d pi = V.row(p[0]), pj = V.row(p[1]), pk = V.row(p[2]), pl = V.row(p[3]);
      const double theta = dihedral(pk, pl, pi, pj);
      const double expect = (pl - pk).norm() / std::tan(theta) / 6.0;
      EXPECT_NEAR(L(p[0], p[1]), expect, 1e-9 * (1 + std::abs(expect))) << "trial " << trial;
    }
  }
}

TEST(CotangentLaplacian, TetGenCubeProperties) {
  TetMesh M = cubeTets();
  ASSERT_GT(M.V.rows(), 50);
  const Eigen::SparseMatrix<double> L = cotangentLaplacian(M.V, M.T);
  ASSERT_EQ(L.rows(), M.V.rows());
  // symmetric
  const Eigen::SparseMatrix<double> D = L - Eigen::SparseMatrix<double>(L.transpose());
  EXPECT_LT(Eigen::MatrixXd(D).cwiseAbs().maxCoeff(), 1e-14);
  // rows sum to zero
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(L.rows());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-12);
  // linear precision: L x = 0 at interior vertices for every linear function x
  const std::set<int> bnd = boundaryVertices(M);
  int interior = 0;
  for (int c = 0; c < 3; ++c) {
    const Eigen::VectorXd x = M.V.col(c) * 2.0 + Eigen::VectorXd::Constant(M.V.rows(), 0.5);
    const Eigen::VectorXd Lx = L * x;
    for (int i = 0; i < L.rows(); ++i)
      if (!bnd.count(i)) {
        EXPECT_NEAR(Lx(i), 0.0, 1e-12) << "vertex " << i;
        interior += c == 0;
      }
  }
  EXPECT_GT(interior, 5);
  // ... and not at boundary vertices in general (the test can fail)
  double bmax = 0;
  const Eigen::VectorXd Lx = L * M.V.col(0);
  for (int i : bnd) bmax = std::max(bmax, std::abs(Lx(i)));
  EXPECT_GT(bmax, 1e-3);
  // negative semidefinite: -L + eps I has a positive LDL' diagonal
  Eigen::SparseMatrix<double> N = -L;
  for (int i = 0; i < N.rows(); ++i) N.coeffRef(i, i) += 1e-9;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(N);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  EXPECT_GT(ldlt.vectorD().minCoeff(), 0.0);
  // diagonal negative
  for (int i = 0; i < L.rows(); ++i) EXPECT_LT(L.coeff(i, i), 0.0);
}

TEST(MassMatrix, SumsToVolume) {
  TetMesh M = cubeTets();
  const Eigen::SparseMatrix<double> Mm = massMatrix(M.V, M.T);
  EXPECT_NEAR(Eigen::MatrixXd(Mm).sum(), 1.0, 1e-12);
  EXPECT_NEAR(Mm.diagonal().sum(), 1.0, 1e-12);
  EXPECT_EQ(Mm.nonZeros(), M.V.rows());  // diagonal
  EXPECT_GT(Mm.diagonal().minCoeff(), 0.0);
  EXPECT_NEAR(Mm.diagonal().sum(), tetVolumes(M).sum(), 1e-12);
}

TEST(MassMatrix, FrameFixedMeshVolume) {
  HW3_FILE(vf, "BBW/results/frame_tetmesh_v.txt");
  HW3_FILE(tf, "BBW/results/frame_tetmesh_t.txt");
  TetMesh M;
  std::string err;
  ASSERT_TRUE(readTetMeshText(vf, tf, M, err)) << err;
  const Eigen::SparseMatrix<double> Mm = massMatrix(M.V, M.T);
  EXPECT_NEAR(Mm.diagonal().sum(), tetVolumes(M).cwiseAbs().sum(), 1e-9);
}

TEST(CotangentLaplacian, TriangleGridLinearPrecision) {
  // a 6x6 grid with irregular diagonals, perturbed interior
  const int n = 6;
  Eigen::MatrixXd V(n * n, 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const bool inner = i > 0 && j > 0 && i < n - 1 && j < n - 1;
      V.row(i * n + j) << i + (inner ? u(rng) : 0), j + (inner ? u(rng) : 0), 0;
    }
  std::vector<Eigen::Vector3i> faces;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + n, c = a + 1, d = a + n + 1;
      if ((i + j) % 2) {
        faces.emplace_back(a, b, d);
        faces.emplace_back(a, d, c);
      } else {
        faces.emplace_back(a, b, c);
        faces.emplace_back(c, b, d);
      }
    }
  Eigen::MatrixXi F(faces.size(), 3);
  for (size_t f = 0; f < faces.size(); ++f) F.row(f) = faces[f].transpose();
  const Eigen::SparseMatrix<double> L = cotangentLaplacian(V, F);
  EXPECT_LT((L * Eigen::VectorXd::Ones(n * n)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd Lx = L * (V.col(0) * 3.0 - V.col(1));
  for (int i = 1; i < n - 1; ++i)
    for (int j = 1; j < n - 1; ++j) EXPECT_NEAR(Lx(i * n + j), 0.0, 1e-12);
  // right triangle (0,0),(1,0),(0,1): L_12 = cot(90)/2 = 0, L_01 = cot(45)/2 = 1/2
  Eigen::MatrixXd V3(3, 3);
  V3 << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Eigen::MatrixXi F3(1, 3);
  F3 << 0, 1, 2;
  const Eigen::MatrixXd L3 = Eigen::MatrixXd(cotangentLaplacian(V3, F3));
  EXPECT_NEAR(L3(0, 1), 0.5, 1e-15);
  EXPECT_NEAR(L3(0, 2), 0.5, 1e-15);
  EXPECT_NEAR(L3(1, 2), 0.0, 1e-15);
  EXPECT_NEAR(Eigen::MatrixXd(massMatrix(V3, F3)).sum(), 0.5, 1e-15);
}

TEST(Bilaplacian, SymmetricPositiveSemidefinite) {
  TetMesh M = cubeTets("pq1.414a0.02");
  const auto L = cotangentLaplacian(M.V, M.T);
  const auto Q = bilaplacian(L, massMatrix(M.V, M.T));
  const Eigen::MatrixXd Qd(Q);
  EXPECT_LT((Qd - Qd.transpose()).cwiseAbs().maxCoeff(), 1e-12 * Qd.cwiseAbs().maxCoeff());
  EXPECT_LT((Q * Eigen::VectorXd::Ones(Q.rows())).cwiseAbs().maxCoeff(),
            1e-10 * Qd.cwiseAbs().maxCoeff());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Qd);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9 * es.eigenvalues().maxCoeff());
}
