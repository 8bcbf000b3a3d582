// TetGen on the homework surfaces: counts, surface vertices first, volume, handles as vertices.
#include <chrono>
#include <cmath>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

struct Meshed {
  TriSurface surface;  // cleaned input
  TetMesh mesh;
  HandleVertices hv;
  int nSurface = 0;
  std::vector<std::string> notes;
};

void meshFile(const std::string& stl, const HandleGeometry& H, Meshed& out,
              const TetgenOptions& opt = TetgenOptions()) {
  TriSurface S;
  std::string err;
  ASSERT_TRUE(readSurface(stl, S, err)) << err;
  out.surface = cleanSurface(S);
  ASSERT_TRUE(tetrahedralizeSurface(S, H, opt, out.mesh, out.hv, out.nSurface, out.notes, err))
      << err;
}

void expectGoodMesh(const Meshed& m, const HandleGeometry& H) {
  const TetMesh& M = m.mesh;
  ASSERT_EQ(m.nSurface, m.surface.V.rows());
  // Surface vertices are the first rows, unchanged.
  EXPECT_EQ(M.V.topRows(m.nSurface), m.surface.V);
  Eigen::VectorXd vol = tetVolumes(M);
  EXPECT_GT(vol.minCoeff(), 0);
  EXPECT_NEAR(vol.sum(), std::abs(enclosedVolume(m.surface)), 1e-9 * vol.sum());
  // With Y the boundary is the input surface, plus the handle points that lay on it (each
  // splits a triangle or an edge: two more triangles per point).
  TriSurface B = boundarySurface(M);
  EXPECT_EQ(B.F.rows(), m.surface.F.rows() + 2 * (B.V.rows() - m.surface.V.rows()));
  EXPECT_NEAR(enclosedVolume(B), vol.sum(), 1e-9 * vol.sum());
  // Every handle is exactly a vertex.
  ASSERT_EQ(m.hv.vertex.size(), H.P.rows());
  for (int i = 0; i < H.P.rows(); ++i) {
    EXPECT_EQ(M.V.row(m.hv.vertex(i)), H.P.row(i)) << "handle " << i;
    EXPECT_EQ(m.hv.distance(i), 0);
  }
}

}  // namespace

TEST(Tetgen, FrameWithHandles) {
  HW3_FILE(stl, "BBW/frame.stl");
  HW3_FILE(hf, "BBW/frame_handles.txt");
  HandleGeometry H = readHandlePositions(hf);
  ASSERT_EQ(H.P.rows(), 5);
  Meshed m;
  meshFile(stl, H, m);
  expectGoodMesh(m, H);
  EXPECT_EQ(m.surface.F.rows(), 96);
  EXPECT_GT(m.mesh.T.rows(), 96 / 3);
  // Handles 0 and 1 lie on faces of the frame (y = 9.5, z = 26), 2-4 on its corners.
  EXPECT_EQ(boundarySurface(m.mesh).V.rows(), m.surface.V.rows() + 2);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("2 handle point(s) on the surface"), std::string::npos);
}

TEST(Tetgen, SpotWithHandles) {
  HW3_FILE(stl, "BBW/spot.stl");
  HW3_FILE(hf, "BBW/spot_handles.txt");
  HandleGeometry H = readHandlePositions(hf);
  ASSERT_EQ(H.P.rows(), 6);
  Meshed m;
  auto t0 = std::chrono::steady_clock::now();
  meshFile(stl, H, m);
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  expectGoodMesh(m, H);
  EXPECT_EQ(m.surface.F.rows(), 5856);
  EXPECT_GT(m.mesh.T.rows(), 5856);
  std::cout << "spot: " << m.mesh.V.rows() << " vertices, " << m.mesh.T.rows() << " tets, " << s
            << " s\n";
}

TEST(Tetgen, BoneSamplesLieOnTheSegment) {
  HW3_FILE(stl, "BBW/frame.stl");
  // Bone 0 runs along the middle of the frame's bottom bar (inside); bone 1 along the bar's
  // outer bottom edge (on the surface, so its samples split surface edges).
  HandleGeometry H;
  H.P.resize(4, 3);
  H.P << -11.25, -11.25, 1.75, 11.25, -11.25, 1.75, -13, -13, 0, 13, -13, 0;
  H.B.resize(2, 2);
  H.B << 0, 1, 2, 3;
  Meshed m;
  TetgenOptions opt;
  opt.boneSpacing = 1.0;
  meshFile(stl, H, m, opt);
  expectGoodMesh(m, H);
  ASSERT_EQ(m.hv.bone.size(), 2u);
  for (int b = 0; b < 2; ++b) {
    const std::vector<int>& bone = m.hv.bone[b];
    Eigen::RowVector3d p = H.P.row(H.B(b, 0)), q = H.P.row(H.B(b, 1));
    EXPECT_GE(bone.size(), size_t(std::ceil((q - p).norm())) + 1);
    EXPECT_EQ(bone.front(), m.hv.vertex(H.B(b, 0)));
    EXPECT_EQ(bone.back(), m.hv.vertex(H.B(b, 1)));
    double last = -1;
    for (int v : bone) {
      Eigen::RowVector3d x = m.mesh.V.row(v);
      double t = (x - p).dot(q - p) / (q - p).squaredNorm();
      EXPECT_LT((p + t * (q - p) - x).norm(), 1e-12 * (q - p).norm());
      EXPECT_GT(t, last);  // ordered from B(b,0) to B(b,1)
      last = t;
    }
  }
}

TEST(Tetgen, SimplifiesLargeSurfaces) {
  HW3_FILE(stl, "BBW/spot.stl");
  Meshed m;
  TetgenOptions opt;
  opt.maxFaces = 2000;
  meshFile(stl, HandleGeometry(), m, opt);
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("simplified"), std::string::npos);
  EXPECT_LE(boundaryFaces(m.mesh.T).rows(), 2000);
  EXPECT_GT(tetVolumes(m.mesh).minCoeff(), 0);
}

TEST(Tetgen, HandleOutsideIsAnError) {
  HW3_FILE(stl, "BBW/frame.stl");
  TriSurface S;
  std::string err;
  ASSERT_TRUE(readSurface(stl, S, err)) << err;
  HandleGeometry H;
  H.P.resize(1, 3);
  H.P << 100, 100, 100;
  TetMesh M;
  HandleVertices hv;
  int n;
  std::vector<std::string> notes;
  EXPECT_FALSE(tetrahedralizeSurface(S, H, TetgenOptions(), M, hv, n, notes, err));
  EXPECT_NE(err.find("handle 0"), std::string::npos) << err;
  EXPECT_NE(err.find("outside"), std::string::npos) << err;
}

TEST(Tetgen, CrashesAndErrorsBecomeMessages) {
  TriSurface box = makeBox({0, 0, 0}, {1, 1, 1});
  TetMesh M;
  HandleVertices hv;
  int n;
  std::vector<std::string> notes;
  std::string err;
  TetgenOptions opt;
  opt.switches = "pYT1e30";  // TetGen 1.5 segfaults here; it runs in a child process
  EXPECT_FALSE(tetrahedralizeSurface(box, HandleGeometry(), opt, M, hv, n, notes, err));
  EXPECT_NE(err.find("TetGen"), std::string::npos) << err;
  opt.switches = "pYd";  // detect intersections only: no tets
  EXPECT_FALSE(tetrahedralizeSurface(box, HandleGeometry(), opt, M, hv, n, notes, err));
  EXPECT_NE(err.find("no tetrahedra"), std::string::npos) << err;
  opt.switches = "pY;rm";
  EXPECT_FALSE(tetrahedralizeSurface(box, HandleGeometry(), opt, M, hv, n, notes, err));
  EXPECT_NE(err.find("bad TetGen switches"), std::string::npos) << err;
  // And the process is still fine afterwards.
  opt.switches = "pq1.414Y";
  EXPECT_TRUE(tetrahedralizeSurface(box, HandleGeometry(), opt, M, hv, n, notes, err)) << err;
  EXPECT_NEAR(tetVolumes(M).sum(), 1.0, 1e-12);
}

TEST(Tetgen, RepairsOpenscadDegenerateTriangles) {
  // openscad's own export: exactly collinear triangles that CGAL counts as self-intersecting.
  HW3_FILE(stl, "CSG/parametric5.stl");
  TriSurface S;
  std::string err;
  ASSERT_TRUE(readSurface(stl, S, err)) << err;
  TriSurface C = cleanSurface(S);
  EXPECT_FALSE(checkNoSelfIntersection(C, err));
  TriSurface R;
  int repaired = 0;
  ASSERT_TRUE(repairDegenerateFaces(C, R, repaired, err)) << err;
  EXPECT_GT(repaired, 0);
  EXPECT_TRUE(checkClosedManifold(cleanSurface(R), err)) << err;
  EXPECT_TRUE(checkNoSelfIntersection(cleanSurface(R), err)) << err;
  EXPECT_NEAR(enclosedVolume(R), enclosedVolume(C), 1e-9 * std::abs(enclosedVolume(C)));
  TetMesh M;
  HandleVertices hv;
  int n;
  std::vector<std::string> notes;
  ASSERT_TRUE(tetrahedralizeSurface(S, HandleGeometry(), TetgenOptions(), M, hv, n, notes, err))
      << err;
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("degenerate"), std::string::npos);
  EXPECT_NEAR(tetVolumes(M).sum(), std::abs(enclosedVolume(C)), 1e-9 * std::abs(enclosedVolume(C)));
}
