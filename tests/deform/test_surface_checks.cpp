// Surface checks before TetGen: cleaning, closed/manifold, self-intersection, simplification.
#include <cmath>

#include "deform/deform.h"
#include "test_util.h"

using namespace deform;

namespace {

TriSurface concat(const TriSurface& a, const TriSurface& b) {
  TriSurface s;
  s.V.resize(a.V.rows() + b.V.rows(), 3);
  s.V << a.V, b.V;
  s.F.resize(a.F.rows() + b.F.rows(), 3);
  s.F << a.F, (b.F.array() + int(a.V.rows())).matrix();
  return s;
}

bool mesh(const TriSurface& S, std::string& err) {
  TetMesh M;
  HandleVertices hv;
  int n;
  std::vector<std::string> notes;
  return tetrahedralizeSurface(S, HandleGeometry(), TetgenOptions(), M, hv, n, notes, err);
}

}  // namespace

TEST(SurfaceChecks, CleanMergesAndDrops) {
  TriSurface box = makeBox({0, 0, 0}, {1, 1, 1});
  // Unshare every vertex (as STL does), add an unreferenced vertex and a degenerate face.
  TriSurface soup;
  soup.V.resize(3 * box.F.rows() + 1, 3);
  soup.F.resize(box.F.rows() + 1, 3);
  for (int f = 0; f < box.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      soup.V.row(3 * f + c) = box.V.row(box.F(f, c));
      soup.F(f, c) = 3 * f + c;
    }
  soup.V.row(3 * box.F.rows()) << 5, 5, 5;
  soup.F.row(box.F.rows()) << 0, 0, 1;
  std::vector<int> map;
  TriSurface c = cleanSurface(soup, &map);
  EXPECT_EQ(c.V.rows(), 8);
  EXPECT_EQ(c.F.rows(), 12);
  EXPECT_EQ(map.back(), -1);
  std::string err;
  EXPECT_TRUE(checkClosedManifold(c, err)) << err;
  EXPECT_TRUE(checkNoSelfIntersection(c, err)) << err;
  EXPECT_NEAR(enclosedVolume(c), 1.0, 1e-15);
}

TEST(SurfaceChecks, OpenSurfaceIsRefused) {
  TriSurface box = makeBox({0, 0, 0}, {1, 1, 1});
  TriSurface open = box;
  open.F.conservativeResize(10, 3);  // drop the top face's two triangles
  std::string err;
  EXPECT_FALSE(checkClosedManifold(open, err));
  EXPECT_NE(err.find("not closed"), std::string::npos) << err;
  EXPECT_FALSE(mesh(open, err));
  EXPECT_NE(err.find("not closed"), std::string::npos) << err;
}

TEST(SurfaceChecks, NonManifoldAndFlippedAreRefused) {
  std::string err;
  TriSurface flipped = makeBox({0, 0, 0}, {1, 1, 1});
  std::swap(flipped.F(0, 1), flipped.F(0, 2));
  EXPECT_FALSE(checkClosedManifold(flipped, err));
  EXPECT_NE(err.find("oriented"), std::string::npos) << err;
  // Two boxes sharing one corner vertex: closed, edge-manifold, but not vertex-manifold.
  TriSurface two =
      cleanSurface(concat(makeBox({0, 0, 0}, {1, 1, 1}), makeBox({1, 1, 1}, {2, 2, 2})));
  EXPECT_FALSE(checkClosedManifold(two, err));
  EXPECT_NE(err.find("not manifold at vertex (1, 1, 1)"), std::string::npos) << err;
  TriSurface none;
  EXPECT_FALSE(checkClosedManifold(none, err));
  EXPECT_FALSE(mesh(none, err));
}

TEST(SurfaceChecks, SelfIntersectionIsRefused) {
  TriSurface a = makeBox({0, 0, 0}, {1, 1, 1}), b = makeBox({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5});
  TriSurface both = concat(a, b);
  std::string err;
  ASSERT_TRUE(checkClosedManifold(both, err)) << err;  // each box is fine on its own
  EXPECT_FALSE(checkNoSelfIntersection(both, err));
  EXPECT_NE(err.find("intersects itself"), std::string::npos) << err;
  EXPECT_FALSE(mesh(both, err));
  EXPECT_NE(err.find("intersects itself"), std::string::npos) << err;
  // Disjoint boxes are two valid solids.
  TriSurface apart = concat(a, makeBox({2, 2, 2}, {3, 3, 3}));
  EXPECT_TRUE(checkNoSelfIntersection(apart, err)) << err;
  EXPECT_TRUE(mesh(apart, err)) << err;
}

TEST(SurfaceChecks, SimplifyKeepsAClosedSurface) {
  TriSurface S = makeSphere(4, 1.0);  // 5120 triangles
  TriSurface out;
  std::string err;
  ASSERT_TRUE(simplifySurface(S, 1000, out, err)) << err;
  EXPECT_LE(out.F.rows(), 1000);
  EXPECT_GT(out.F.rows(), 900);
  EXPECT_TRUE(checkClosedManifold(cleanSurface(out), err)) << err;
  EXPECT_NEAR(enclosedVolume(out), enclosedVolume(S), 0.02 * enclosedVolume(S));
}

TEST(SurfaceChecks, ClassifiesPoints) {
  TriSurface box = makeBox({0, 0, 0}, {1, 1, 1});
  Eigen::MatrixXd P(3, 3);
  P << 0.5, 0.5, 0.5, 1, 0.5, 0.5, 2, 0.5, 0.5;
  std::vector<int> side = classifyPoints(box, P);
  EXPECT_EQ(side, (std::vector<int>{1, 0, -1}));
}

TEST(SurfaceChecks, MergesNearlyCoincidentVertices) {
  TriSurface box = makeBox({0, 0, 0}, {1, 1, 1});
  // Split vertex 7 into a twin 1e-12 away used by half of its triangles.
  TriSurface S = box;
  S.V.conservativeResize(9, 3);
  S.V.row(8) = box.V.row(7) + Eigen::RowVector3d(1e-12, 0, 0);
  for (int f = 0; f < 6; ++f)
    for (int c = 0; c < 3; ++c)
      if (S.F(f, c) == 7) S.F(f, c) = 8;
  std::string err;
  EXPECT_FALSE(checkClosedManifold(cleanSurface(S), err));
  int merged = 0;
  TriSurface M = mergeCloseVertices(S, 1e-9, merged);
  EXPECT_EQ(merged, 1);
  EXPECT_EQ(M.V.rows(), 8);
  EXPECT_EQ(M.V.row(7), box.V.row(7));  // the first occurrence keeps its row and position
  EXPECT_TRUE(checkClosedManifold(M, err)) << err;
  TriSurface P;
  std::vector<std::string> notes;
  ASSERT_TRUE(prepareSurface(S, 0, P, notes, err)) << err;
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("merged 1"), std::string::npos);
  EXPECT_EQ(mergeCloseVertices(box, 1e-9, merged).V.rows(), 8);
  EXPECT_EQ(merged, 0);
}
