// BBW is unique in practice on a TetGen mesh of a simplified surface whose handles lie next to
// its vertices (the situation of tyra and bunny in bench/bbw): two independent solver paths,
// the damped primal-dual active set (the default) and the interior point method followed by
// an active-set polish, reach the same weights. Bunny simplified to 2,000 triangles keeps the
// difficulty (handle points a rounding error away from surface vertices, needle triangles in
// bunny.stl itself) at a size that solves in about a second.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(BBWUnique, SimplifiedBunnyTwoSolverPathsAgree) {
  HW3_FILE(stl, "BBW/bunny.stl");
  HW3_FILE(hf, "BBW/bunny_handles.txt");
  std::string err;
  TriSurface S;
  ASSERT_TRUE(readSurface(stl, S, err)) << err;
  Handles H;
  ASSERT_TRUE(readHandles(hf, H, err)) << err;
  HandleGeometry G;
  G.P = H.C;
  G.B = H.BE;
  TetgenOptions topt;
  topt.maxFaces = 2000;
  TetMesh M;
  HandleVertices hv;
  int ns = 0;
  std::vector<std::string> notes;
  ASSERT_TRUE(tetrahedralizeSurface(S, G, topt, M, hv, ns, notes, err)) << err;
  // the case is exercised: handles next to surface vertices took those vertices
  bool moved = false;
  for (const std::string& n : notes) moved = moved || n.find("moved onto nearby handle") != n.npos;
  EXPECT_TRUE(moved) << "no handle was next to a surface vertex: the test lost its point";

  // no needle edges from the handle insertion: the shortest edge is a sizeable fraction of the
  // mean (inserting a handle 1e-5 from a vertex used to leave an edge of that length)
  double shortest = 1e300, mean = 0;
  for (Eigen::Index t = 0; t < M.T.rows(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const double l = (M.V.row(M.T(t, a)) - M.V.row(M.T(t, b))).norm();
        shortest = std::min(shortest, l);
        mean += l;
      }
  mean /= 6.0 * M.T.rows();
  EXPECT_GT(shortest, 0.05 * mean);

  HandleConstraints hc;
  ASSERT_TRUE(handleConstraints(M.V, H, HandleRule(), hc, err)) << err;
  Eigen::MatrixXd Wa, Wi;
  SolveReport ra, ri;
  auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(bbwWeights(M.V, M.T, hc, BBWOptions(), Wa, ra)) << ra.message;
  const double ta = seconds(t0);
  BBWOptions ipm;
  ipm.interior_point = true;
  t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(bbwWeights(M.V, M.T, hc, ipm, Wi, ri)) << ri.message;
  const double ti = seconds(t0);
  const double diff = (Wa - Wi).cwiseAbs().maxCoeff();
  std::cout << "bunny (2000 triangles): " << M.V.rows() << " vertices, " << M.T.rows()
            << " tets; active set " << ta << " s, " << ra.iterations << " it, KKT "
            << ra.kkt_residual << "; interior point " << ti << " s, " << ri.iterations
            << " it, KKT " << ri.kkt_residual << "; max |difference| " << diff << "\n";
  EXPECT_LE(ra.kkt_residual, 1e-8);
  EXPECT_LE(ri.kkt_residual, 1e-8);
  EXPECT_LT(diff, 1e-6);
  EXPECT_GE(Wa.minCoeff(), 0.0);
  EXPECT_LE(Wa.maxCoeff(), 1.0 + 1e-12);
}
