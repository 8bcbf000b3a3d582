// Cap triangulation invariants: no added points, n + 2h - 2c triangles (c components),
// counter-clockwise triangles whose areas sum to the polygon's.
#include "oracle.h"

using namespace csg;
using namespace csg2d_test;

namespace {

void checkTriangulation(const Polygon2& p, size_t holes, size_t parts = 1) {
  std::vector<Vec2> v;
  std::vector<std::array<int, 3>> t;
  ASSERT_TRUE(triangulate(p, &v, &t));
  const size_t n = outlineVertices(p);
  EXPECT_EQ(v.size(), n);
  EXPECT_EQ(t.size(), n + 2 * holes - 2 * parts);
  double sum = 0;
  for (const auto& tri : t) {
    const double a = signedArea({v[tri[0]], v[tri[1]], v[tri[2]]});
    EXPECT_GT(a, 0);
    sum += a;
  }
  EXPECT_NEAR(sum, polygonArea(p), 1e-9 * std::max(1.0, std::fabs(sum)));
}

}  // namespace

TEST(Triangulate, ConvexConcaveAndHoles) {
  checkTriangulation(makeSquare(3, 2, false), 0);
  checkTriangulation(makeCircle(5, 40), 0);
  Polygon2 comb;
  comb.outlines.push_back(
      {{{0, 0}, {10, 0}, {10, 5}, {8, 1}, {6, 5}, {4, 1}, {2, 5}, {0, 5}}, true});
  checkTriangulation(comb, 0);
  const Polygon2 outer = makeSquare(20, 20, false);
  Mat4 m = identity4();
  m[0][3] = 5;
  m[1][3] = 5;
  const Polygon2 h1 = transformPolygon(makeCircle(2, 10), m);
  m[0][3] = 14;
  m[1][3] = 12;
  const Polygon2 h2 = transformPolygon(makeSquare(3, 3, false), m);
  checkTriangulation(clipperBoolean(BoolOp::Difference, {&outer, &h1, &h2}), 2);
}

TEST(Triangulate, IslandInsideAHole) {
  // Square with a square hole and a smaller square island in the hole (nesting 3 levels).
  const Polygon2 a = makeSquare(20, 20, true), b = makeSquare(12, 12, true);
  const Polygon2 frame = clipperBoolean(BoolOp::Difference, {&a, &b});
  const Polygon2 island = makeSquare(4, 4, true);
  const Polygon2 all = clipperBoolean(BoolOp::Union, {&frame, &island});
  ASSERT_EQ(all.outlines.size(), 3u);
  checkTriangulation(all, 1, 2);
}

TEST(Triangulate, OutlinesTouchingAtAVertex) {
  // Two squares meeting at one corner: Clipper keeps two outlines sharing a point.
  Polygon2 a = makeSquare(1, 1, false);
  Mat4 m = identity4();
  m[0][3] = 1;
  m[1][3] = 1;
  const Polygon2 b = transformPolygon(makeSquare(1, 1, false), m);
  const Polygon2 u = clipperBoolean(BoolOp::Union, {&a, &b});
  std::vector<Vec2> v;
  std::vector<std::array<int, 3>> t;
  ASSERT_TRUE(triangulate(u, &v, &t));
  double sum = 0;
  for (const auto& tri : t) sum += signedArea({v[tri[0]], v[tri[1]], v[tri[2]]});
  EXPECT_NEAR(sum, 2.0, 1e-12);
  EXPECT_EQ(t.size(), 4u);
}
