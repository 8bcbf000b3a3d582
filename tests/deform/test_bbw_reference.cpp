// BBW against the homework's reference weights (cube voxel, 5-split; the fixed frame mesh with the
// homework's handle rule), and BBW invariants on TetGen meshes of frame.stl and spot.stl.
#include <chrono>
#include <cmath>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

Handles loadHandles(const std::string& path) {
  Handles H;
  std::string err;
  EXPECT_TRUE(readHandles(path, H, err)) << err;
  return H;
}

Eigen::MatrixXd referenceWeights(const std::string& path) {
  Eigen::MatrixXd A;
  std::string err;
  EXPECT_TRUE(readTable(path, A, err)) << err;
  return weightsFromLbs(A);
}

struct Meshed {
  TetMesh mesh;
  Handles H;
  HandleConstraints hc;
};

// TetGen mesh of a homework surface with its handles inserted as vertices.
bool meshWithHandles(const std::string& stl, const std::string& handles, Meshed& m) {
  std::string err;
  TriSurface S;
  EXPECT_TRUE(readSurface(stl, S, err)) << err;
  m.H = loadHandles(handles);
  HandleGeometry G;
  G.P = m.H.C;
  G.B = m.H.BE;
  HandleVertices hv;
  int ns = 0;
  std::vector<std::string> notes;
  if (!tetrahedralizeSurface(S, G, TetgenOptions(), m.mesh, hv, ns, notes, err)) {
    ADD_FAILURE() << err;
    return false;
  }
  if (!handleConstraints(m.mesh.V, m.H, HandleRule(), m.hc, err)) {
    ADD_FAILURE() << err;
    return false;
  }
  return true;
}

void expectInvariants(const Meshed& m, const Eigen::MatrixXd& W, const SolveReport& rep) {
  EXPECT_TRUE(rep.ok) << rep.message;
  EXPECT_LE(rep.kkt_residual, 1e-8);
  EXPECT_GE(W.minCoeff(), 0.0);
  EXPECT_LE(W.maxCoeff(), 1.0 + 1e-12);
  EXPECT_LT((W.rowwise().sum() - Eigen::VectorXd::Ones(W.rows())).cwiseAbs().maxCoeff(), 1e-12);
  for (Eigen::Index k = 0; k < m.hc.b.size(); ++k)
    for (int j = 0; j < W.cols(); ++j) EXPECT_EQ(W(m.hc.b(k), j), m.hc.owner[k] == j ? 1.0 : 0.0);
  // every handle has some influence
  for (int j = 0; j < W.cols(); ++j) EXPECT_GT(W.col(j).sum(), 1.0);
}

// BBW weights of M and their largest difference from the homework's reference weights (an LBS
// matrix file) of the same shape.
void bbwAgainstReference(const TetMesh& M, const HandleConstraints& hc, const std::string& ref,
                         Eigen::MatrixXd& W, SolveReport& rep, double& diff) {
  ASSERT_TRUE(bbwWeights(M.V, M.T, hc, BBWOptions(), W, rep)) << rep.message;
  const Eigen::MatrixXd R = referenceWeights(ref);
  ASSERT_EQ(R.rows(), W.rows());
  ASSERT_EQ(R.cols(), W.cols());
  diff = (W - R).cwiseAbs().maxCoeff();
}

}  // namespace

TEST(BBWReference, CubeVoxelFiveSplit) {
  HW3_FILE(vox, "BBW/cube_voxel_info.txt");
  HW3_FILE(hf, "BBW/cube_voxel_handles.txt");
  HW3_FILE(ref, "BBW/results/cube_voxel_bbw_weights_std.txt");
  VoxelGrid G;
  TetMesh M;
  std::string err;
  ASSERT_TRUE(readVoxelGrid(vox, G, err)) << err;
  ASSERT_TRUE(voxelsToTets(G, 5, M, err)) << err;
  const Handles H = loadHandles(hf);
  HandleConstraints hc;
  ASSERT_TRUE(handleConstraints(M.V, H, HandleRule(), hc, err)) << err;
  EXPECT_EQ(hc.b.size(), 3);
  Eigen::MatrixXd W;
  SolveReport rep;
  double diff = 0;
  ASSERT_NO_FATAL_FAILURE(bbwAgainstReference(M, hc, ref, W, rep, diff));
  std::cout << "cube voxel BBW: max |W - reference| = " << diff << "\n";
  EXPECT_LT(diff, 1e-5);
}

TEST(BBWReference, FrameFixedMeshHomeworkRule) {
  HW3_FILE(vf, "BBW/results/frame_tetmesh_v.txt");
  HW3_FILE(tf, "BBW/results/frame_tetmesh_t.txt");
  HW3_FILE(hf, "BBW/frame_handles.txt");
  HW3_FILE(ref, "BBW/results/frame_bbw_weights.txt");
  TetMesh M;
  std::string err;
  ASSERT_TRUE(readTetMeshText(vf, tf, M, err)) << err;
  const Handles H = loadHandles(hf);
  ASSERT_EQ(H.count(), 5);
  // default rule: handle 0 is 0.00265 from the nearest vertex, an error that names it
  HandleConstraints hc;
  EXPECT_FALSE(handleConstraints(M.V, H, HandleRule(), hc, err));
  EXPECT_NE(err.find("point handle 0"), std::string::npos) << err;
  // the homework's rule: squared distance 1e-7, i.e. distance 3.2e-4; handle 0 unconstrained
  HandleRule rule;
  rule.tolerance = 3.2e-4;
  ASSERT_TRUE(handleConstraints(M.V, H, rule, hc, err)) << err;
  ASSERT_EQ(hc.warnings.size(), 1u);
  EXPECT_NE(hc.warnings[0].find("point handle 0"), std::string::npos) << hc.warnings[0];
  Eigen::MatrixXd W;
  SolveReport rep;
  double diff = 0;
  ASSERT_NO_FATAL_FAILURE(bbwAgainstReference(M, hc, ref, W, rep, diff));
  std::cout << "frame BBW: max |W - reference| = " << diff << " (" << rep.message << ")\n";
  EXPECT_LT(diff, 1e-4);
  EXPECT_EQ(W.col(0).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BBWInvariants, FrameTetGen) {
  HW3_FILE(stl, "BBW/frame.stl");
  HW3_FILE(hf, "BBW/frame_handles.txt");
  Meshed m;
  ASSERT_TRUE(meshWithHandles(stl, hf, m));
  EXPECT_TRUE(m.hc.warnings.empty());
  Eigen::MatrixXd W;
  SolveReport rep;
  ASSERT_TRUE(bbwWeights(m.mesh.V, m.mesh.T, m.hc, BBWOptions(), W, rep)) << rep.message;
  expectInvariants(m, W, rep);
  // poses: identity reproduces the rest shape; a common translation translates everything
  const Eigen::MatrixXd A = lbsMatrix(m.mesh.V, W);
  const int h = m.H.count();
  EXPECT_LT((applyPose(A, identityPose(h)) - m.mesh.V).cwiseAbs().maxCoeff(), 1e-12);
  Pose P = identityPose(h);
  const Eigen::RowVector3d t(1.5, -2.25, 0.75);
  for (int j = 0; j < h; ++j) P.row(4 * j + 3) = t;
  const Eigen::MatrixXd moved = applyPose(A, P);
  EXPECT_LT((moved - (m.mesh.V.rowwise() + t)).cwiseAbs().maxCoeff(), 1e-12);
  // moving one handle moves its vertex by exactly that
  Pose P1 = identityPose(h);
  P1.row(4 * 2 + 3) = t;
  const Eigen::MatrixXd one = applyPose(A, P1);
  for (Eigen::Index k = 0; k < m.hc.b.size(); ++k) {
    const Eigen::RowVector3d d = one.row(m.hc.b(k)) - m.mesh.V.row(m.hc.b(k));
    EXPECT_LT((d - (m.hc.owner[k] == 2 ? t : Eigen::RowVector3d::Zero())).norm(), 1e-12);
  }
}

TEST(BBWInvariants, SpotTetGenBoundsAndNoBounds) {
  HW3_FILE(stl, "BBW/spot.stl");
  HW3_FILE(hf, "BBW/spot_handles.txt");
  Meshed m;
  ASSERT_TRUE(meshWithHandles(stl, hf, m));
  Eigen::MatrixXd W;
  SolveReport rep;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(bbwWeights(m.mesh.V, m.mesh.T, m.hc, BBWOptions(), W, rep)) << rep.message;
  std::cout << "spot: " << m.mesh.V.rows() << " vertices, " << m.mesh.T.rows() << " tets, BBW "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s, " << rep.iterations << " iterations, KKT " << rep.kkt_residual << "\n";
  expectInvariants(m, W, rep);
  // the plain active-set path (no damping, no cap on additions) reaches the same solution (a
  // converged-solution check)
  BBWOptions plain;
  plain.add_fraction = 0.0;
  plain.add_cap = 0;
  Eigen::MatrixXd Wp;
  SolveReport rp;
  ASSERT_TRUE(bbwWeights(m.mesh.V, m.mesh.T, m.hc, plain, Wp, rp)) << rp.message;
  EXPECT_LT((Wp - W).cwiseAbs().maxCoeff(), 1e-6);
  // without bounds (the homework's question 3.1) the weights go negative somewhere
  BBWOptions nb;
  nb.bounds = false;
  Eigen::MatrixXd Wn;
  SolveReport rn;
  ASSERT_TRUE(bbwWeights(m.mesh.V, m.mesh.T, m.hc, nb, Wn, rn)) << rn.message;
  std::cout << "spot --no-bounds: min weight " << Wn.minCoeff() << "\n";
  EXPECT_LT(Wn.minCoeff(), -1e-4);
  EXPECT_LT((Wn.rowwise().sum() - Eigen::VectorXd::Ones(Wn.rows())).cwiseAbs().maxCoeff(), 1e-9);
  // without normalization (question 3.2) rows do not sum to 1 exactly, but bounds hold
  BBWOptions nn;
  nn.normalize = false;
  Eigen::MatrixXd Wu;
  SolveReport ru;
  ASSERT_TRUE(bbwWeights(m.mesh.V, m.mesh.T, m.hc, nn, Wu, ru)) << ru.message;
  EXPECT_GE(Wu.minCoeff(), 0.0);
  EXPECT_LE(Wu.maxCoeff(), 1.0);
  EXPECT_GT((Wu.rowwise().sum() - Eigen::VectorXd::Ones(Wu.rows())).cwiseAbs().maxCoeff(), 1e-6);
  // normalizing the unnormalized result gives the default result
  Eigen::MatrixXd Wn2 = Wu;
  normalizeRows(Wn2);
  EXPECT_LT((Wn2 - W).cwiseAbs().maxCoeff(), 1e-12);
}
